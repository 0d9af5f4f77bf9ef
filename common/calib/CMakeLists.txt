# common/calib: the calibration procedures of paper §3.2-3.3 (the models they produce live in
# common/radiometry, common/camera and common/rig). One library per procedure or stage:
#   radiometric  blackbody set points -> DN = K L(T) + B, and a model that holds over the working range
#   intrinsic    heated-checkerboard views -> pinhole + distortion (OpenCV)
#   capture      a static scene (accumulated LiDAR points + mean thermal image) from a recording
#   lidar_edges  depth-continuous edges from intersections of fitted planes (PCL)
#   extrinsic    thermal edges, matching, the noise model and the SE(3) solve of T_cam_lidar
#   procedures   whole procedures over those stages, shared by thermolio-calib and the daemon's on-rig solve
foreach(stage radiometric intrinsic capture lidar_edges extrinsic procedures)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
