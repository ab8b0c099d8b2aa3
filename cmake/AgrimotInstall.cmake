# Installs the headers and a relocatable CMake package in <prefix>/share/cmake/agrimot with one
# target file per component, so find_package(agrimot CONFIG COMPONENTS io opencv) loads exactly
# what was asked for and finds each component's dependencies through find_dependency.

include(CMakePackageConfigHelpers)

set(AGRIMOT_INSTALL_CMAKEDIR "share/cmake/agrimot" CACHE STRING
    "Where the installed CMake package files go, relative to the prefix")

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# agrimot_install_component(<target> <export-set>)
function(agrimot_install_component target export_set)
  install(TARGETS ${target} EXPORT ${export_set})
  install(EXPORT ${export_set} NAMESPACE agrimot:: DESTINATION ${AGRIMOT_INSTALL_CMAKEDIR})
endfunction()

agrimot_install_component(agrimot agrimot-targets)
foreach(component IN LISTS AGRIMOT_COMPONENTS)
  install(DIRECTORY adapters/${component}/include/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/agrimot-${component})
  agrimot_install_component(agrimot_${component} agrimot-${component}-targets)
endforeach()

configure_package_config_file(
  cmake/agrimotConfig.cmake.in
  "${PROJECT_BINARY_DIR}/agrimotConfig.cmake"
  INSTALL_DESTINATION ${AGRIMOT_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/agrimotConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/agrimotConfig.cmake"
              "${PROJECT_BINARY_DIR}/agrimotConfigVersion.cmake"
        DESTINATION ${AGRIMOT_INSTALL_CMAKEDIR})
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/agrimot)
