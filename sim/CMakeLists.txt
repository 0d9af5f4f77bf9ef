# sim/: emulated devices for tests and demos. Depends only on common/ and the wire protocols.
# One static library per area, named thermolio_sim_<area>.
foreach(area rig sensors scene thermal trajectory livox mavlink gige app calib)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
