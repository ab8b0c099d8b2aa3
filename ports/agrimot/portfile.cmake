# Overlay port for the agrimot checkout this file lives in:
#   vcpkg install --overlay-ports=ports agrimot[io]
# The sources are taken from the repository around the port, so no download or hash is needed.
set(SOURCE_PATH "${CMAKE_CURRENT_LIST_DIR}/../..")

vcpkg_check_features(OUT_FEATURE_OPTIONS feature_options
  FEATURES
    io     AGRIMOT_WITH_IO
    io     AGRIMOT_WITH_L515
    opencv AGRIMOT_WITH_OPENCV)

vcpkg_cmake_configure(
  SOURCE_PATH "${SOURCE_PATH}"
  OPTIONS
    ${feature_options}
    -DAGRIMOT_BUILD_TESTS=OFF
    -DAGRIMOT_BUILD_EXAMPLES=OFF
    -DAGRIMOT_BUILD_BENCHMARKS=OFF
    -DAGRIMOT_BUILD_PYTHON=OFF
    -DAGRIMOT_INSTALL=ON
    -DAGRIMOT_WITH_SIM=ON
    -DAGRIMOT_WITH_ABB=ON)
vcpkg_cmake_install()
vcpkg_cmake_config_fixup(PACKAGE_NAME agrimot CONFIG_PATH share/cmake/agrimot)

# Header-only: nothing is built per configuration.
file(REMOVE_RECURSE "${CURRENT_PACKAGES_DIR}/debug")
file(INSTALL "${CMAKE_CURRENT_LIST_DIR}/usage" DESTINATION "${CURRENT_PACKAGES_DIR}/share/${PORT}")
vcpkg_install_copyright(FILE_LIST "${SOURCE_PATH}/LICENSE")
