# One folder per client program: thermolio-<verb>; cli/ holds what those with subcommands share.
foreach(client cli record ctl analyze calib view)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${client}/CMakeLists.txt)
    add_subdirectory(${client})
  endif()
endforeach()
