# The fusion pipeline (common/fusion/FusionPipeline) driven deterministically: frames and scans in chosen
# orders and times against a wall whose temperature is analytic (frames rendered by ray casting through the
# rig's camera and radiometry): when each scan goes out, the camera-timeout paths (data time and wall time), a
# frame arriving late, a LIO re-initialisation (new map session), a calibration swap.
thermolio_unit_test(test_fusion_pipeline
  SOURCES
    FusionPipelineTest.cpp
  LINK thermolio_common_fusion thermolio_common_rig thermolio_sim_rig)
