# Finds the libraries agrimot's targets need. The core needs Eigen alone; every other dependency
# belongs to one optional target, which is switched on by default when its library is found.
# Asking for a target explicitly (-DAGRIMOT_WITH_X=ON) without its library is an error that names
# the Debian package to install.

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  message(FATAL_ERROR "agrimot: Eigen3 >= 3.3 not found; install it: apt-get install libeigen3-dev")
endif()

find_package(nlohmann_json 3.10 QUIET)
find_package(OpenCV QUIET COMPONENTS core imgcodecs)

# agrimot_optional(<NAME> <found> <debian-package> <description>)
# Declares AGRIMOT_WITH_<NAME>, ON by default when <found>; ON without <found> is fatal.
macro(agrimot_optional name found package description)
  if(${found})
    set(agrimot_default_${name} ON)
  else()
    set(agrimot_default_${name} OFF)
  endif()
  option(AGRIMOT_WITH_${name} "${description}" ${agrimot_default_${name}})
  if(AGRIMOT_WITH_${name} AND NOT ${found})
    message(FATAL_ERROR
      "agrimot: AGRIMOT_WITH_${name} is ON but its dependency is missing; install it: apt-get install ${package}")
  endif()
endmacro()

agrimot_optional(IO nlohmann_json_FOUND nlohmann-json3-dev "Build agrimot::io (JSON, MOT txt, PCD)")
set(agrimot_true TRUE)
agrimot_optional(SIM agrimot_true "" "Build agrimot::sim (synthetic greenhouse)")
agrimot_optional(OPENCV OpenCV_FOUND libopencv-dev "Build the agrimot::opencv adapter")
agrimot_optional(L515 nlohmann_json_FOUND nlohmann-json3-dev "Build the agrimot::l515 adapter")
agrimot_optional(ABB agrimot_true "" "Build the agrimot::abb adapter")
