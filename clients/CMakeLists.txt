# One folder per client program: thermolio-<verb>.
foreach(client record ctl analyze calib)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${client}/CMakeLists.txt)
    add_subdirectory(${client})
  endif()
endforeach()
