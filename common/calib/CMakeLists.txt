# common/calib: the calibration procedures of paper §3.2-3.3 (the models they produce live in
# common/radiometry, common/camera and common/rig). One library per procedure or stage:
#   radiometric   blackbody set points -> DN = K L(T) + B, and a model that holds over the working range
#   intrinsic     heated-checkerboard views -> pinhole + distortion (OpenCV)
#   capture       a static scene (accumulated LiDAR points + mean thermal image) and the window that makes it
#   lidar_edges   depth-continuous edges from intersections of fitted planes (PCL)
#   extrinsic     thermal edges, matching, the noise model and the SE(3) solve of T_cam_lidar
#   procedures    whole procedures over those stages, shared by thermolio-calib and the daemon's on-rig solve
#   online        the same solver fed online, with views gathered on the move from the LIO (issue 14 §5)
#   recording_io  the I/O: a static capture read out of a recording (MCAP, CDR, Livox packets)
# The maths (all but recording_io) is pure: checked below, at configure time.
foreach(stage radiometric intrinsic capture lidar_edges extrinsic procedures online recording_io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

# Stops the configuration when `target` links one of the recording/DDS libraries, directly or through
# another thermolio_ library.
function(thermolio_calib_require_pure target)
  set(forbidden thermolio_common_dds thermolio_common_mcap thermolio_common_recording)
  set(pending ${target})
  set(seen "")
  while(pending)
    list(POP_FRONT pending current)
    if(current IN_LIST seen OR NOT TARGET ${current})
      continue()
    endif()
    list(APPEND seen ${current})
    get_target_property(links ${current} LINK_LIBRARIES)
    if(NOT links)
      continue()
    endif()
    foreach(link ${links})
      if(link IN_LIST forbidden)
        message(FATAL_ERROR "${target} is calibration maths (pure common/) but links ${link} through ${current}: "
                            "reading recordings belongs in thermolio_common_calib_recording_io")
      endif()
      if(link MATCHES "^thermolio_")
        list(APPEND pending ${link})
      endif()
    endforeach()
  endwhile()
endfunction()
foreach(stage radiometric intrinsic capture lidar_edges extrinsic procedures online)
  if(TARGET thermolio_common_calib_${stage})
    thermolio_calib_require_pure(thermolio_common_calib_${stage})
  endif()
endforeach()
