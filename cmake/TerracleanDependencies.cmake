# System dependencies, all from Debian's -dev packages. A missing one stops the
# configure step with the apt package that provides it.

macro(terraclean_require package apt_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "terraclean needs ${package}, which was not found.\n"
      "Install it with:  sudo apt-get install ${apt_package}\n"
      "(or run scripts/setup.sh, which installs every system package terraclean needs)")
  endif()
endmacro()

terraclean_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
terraclean_require(nlohmann_json nlohmann-json3-dev 3.10)
terraclean_require(box2d libbox2d-dev 2.4)
terraclean_require(OpenCV "libopencv-dev libopencv-contrib-dev" 4.5 COMPONENTS core imgproc imgcodecs videoio calib3d aruco)
terraclean_require(CLI11 libcli11-dev 2.0)

if(TERRACLEAN_BUILD_TESTS)
  terraclean_require(GTest libgtest-dev)
endif()
if(TERRACLEAN_BUILD_BENCHMARKS)
  terraclean_require(benchmark libbenchmark-dev)
endif()
if(TERRACLEAN_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "terraclean needs pybind11: pip install pybind11 (pip install . brings it)")
  endif()
endif()
