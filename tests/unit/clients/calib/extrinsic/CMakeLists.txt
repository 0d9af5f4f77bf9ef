# thermolio-calib extrinsic's command line (clients/calib/extrinsic): the algorithm keys it runs with from
# --config, --set and the options that are their shorthands.
thermolio_unit_test(test_clients_calib_extrinsic
  SOURCES ExtrinsicConfigTest.cpp
  LINK thermolio_calib_cli_extrinsic)
