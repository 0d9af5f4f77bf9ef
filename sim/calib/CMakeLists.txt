# sim/calib: simulated inputs of the calibration procedures that no scene file describes: an extended
# blackbody at commanded temperatures and a heated checkerboard at varied poses. (The extrinsic
# calibration's scene is an ordinary scene file, sim/scenes/calibration.yaml.)
foreach(part blackbody checkerboard)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
