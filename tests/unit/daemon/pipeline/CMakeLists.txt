# The daemon stages' shared worker (daemon/pipeline/StageWorker) with a toy algorithm: drain, the
# end-of-stream flush, overload drops, an exception in a pass, requests between passes, stop.
thermolio_unit_test(test_daemon_pipeline
  SOURCES
    StageWorkerTest.cpp
  LINK thermolio_daemon_core)
