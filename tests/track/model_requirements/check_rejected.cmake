# Compiles SOURCE, which must fail, and checks that the compiler says EXPECTED and reports at most
# MAX_ERRORS errors: a model that misses a requirement gets a sentence, not a page of errors.
#   cmake -DCOMPILER=... -DSOURCE=... -DINCLUDES="a;b" -DEXPECTED=regex -DMAX_ERRORS=n -P this
set(include_flags "")
foreach(dir IN LISTS INCLUDES)
  list(APPEND include_flags "-I${dir}")
endforeach()
execute_process(
  COMMAND "${COMPILER}" -std=c++17 -fsyntax-only ${include_flags} "${SOURCE}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE out)
if(status EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but its model must be rejected")
endif()
if(NOT out MATCHES "${EXPECTED}")
  message(FATAL_ERROR "${SOURCE}: the compiler did not say \"${EXPECTED}\":\n${out}")
endif()
string(REGEX MATCHALL "error:" errors "${out}")
list(LENGTH errors count)
if(count GREATER MAX_ERRORS)
  message(FATAL_ERROR "${SOURCE}: ${count} errors, more than ${MAX_ERRORS}:\n${out}")
endif()
message(STATUS "${SOURCE}: rejected with ${count} error(s), saying \"${EXPECTED}\"")
