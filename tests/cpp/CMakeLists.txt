# GoogleTest unit tests of the plain physics units in src/physics.
find_package(GTest REQUIRED)
file(GLOB MAGI_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(magi_physics_tests ${MAGI_UNIT_TESTS})
target_link_libraries(magi_physics_tests PRIVATE magiphysics GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(magi_physics_tests)
# the block form of the pair terms, compiled as the pair loop compiles it
# (and at each vector level: no fused multiply-adds, as the plugin)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/test_sph_pair_block.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-trapping-math;-ffp-contract=off")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/test_block_select.cpp PROPERTIES COMPILE_OPTIONS
  "-ffp-contract=off")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/test_kernel_block.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-trapping-math")
