# libFuzzer harnesses for the file readers, built with clang apart from the catkin build (catkin
# reads only the package root's CMakeLists.txt): `make fuzz` configures this folder with clang.
cmake_minimum_required(VERSION 3.10)
project(shelf_rearrangement_fuzz CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(PACKAGE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(Eigen3 REQUIRED)
find_package(Bullet REQUIRED)
find_package(ompl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

set(SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# The core library's sources the readers need (the roadmap's file shares its translation unit with
# the roadmap build, hence robot, collision and grasps; the config's readers sit in every layer),
# instrumented for coverage (fuzzer-no-link) and the sanitizers. The planners are left out: half
# the compile time.
set(CORE ${PACKAGE_DIR}/src/shelf_rearrangement)
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CORE}/util/*.cpp ${CORE}/scene/*.cpp ${CORE}/robot/*.cpp
  ${CORE}/collision/*.cpp ${CORE}/grasps/*.cpp ${CORE}/*/*_settings.cpp)
list(APPEND CORE_SOURCES ${CORE}/roadmap/labeled_roadmap.cpp ${CORE}/motion/motion_types.cpp
  ${CORE}/task/solution_io.cpp ${CORE}/task/config.cpp)
list(REMOVE_DUPLICATES CORE_SOURCES)
add_library(core_fuzz STATIC ${CORE_SOURCES})
target_include_directories(core_fuzz PUBLIC
  ${PACKAGE_DIR}/src ${EIGEN3_INCLUDE_DIR} ${BULLET_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS}
  ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})
target_compile_definitions(core_fuzz PUBLIC FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
  SHELF_REARRANGEMENT_SOURCE_DIR="${PACKAGE_DIR}")
target_compile_options(core_fuzz PUBLIC -O1 -g1 ${SANITIZERS} -fsanitize=fuzzer-no-link)
# orocos-kdl first, as in the package's CMakeLists.txt (which says why).
target_link_libraries(core_fuzz PUBLIC
  ${orocos_kdl_LIBRARIES} BulletCollision LinearMath ${OMPL_LIBRARIES} ${urdfdom_LIBRARIES}
  yaml-cpp Threads::Threads)

foreach(HARNESS fuzz_instance fuzz_scene fuzz_solution fuzz_roadmap_cache)
  add_executable(${HARNESS} ${HARNESS}.cpp)
  target_link_libraries(${HARNESS} core_fuzz ${SANITIZERS} -fsanitize=fuzzer)
endforeach()
