# common/: the library every program links. Pure computation and file formats; no threads of its own, and no
# sockets outside net/ (the one small I/O library, for the Livox driver and emulator).
# One static library per area, named thermolio_common_<area>.
# livox/scan (Livox packets -> LIO scans) is apart from livox (the wire protocol): the simulator links only the
# latter.
foreach(area util config dds status codec mcap recording livox mavlink net timesync camera radiometry rig geometry lio livox/scan
        fusion mapio render calib preview session anomaly)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
