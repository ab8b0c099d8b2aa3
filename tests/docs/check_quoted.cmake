# Fails unless the text of SOURCE appears verbatim inside a ```cpp block of DOC.
file(READ "${DOC}" doc)
file(READ "${SOURCE}" source)
string(FIND "${doc}" "```cpp\n${source}```" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${DOC} does not quote ${SOURCE} verbatim in a ```cpp block")
endif()
