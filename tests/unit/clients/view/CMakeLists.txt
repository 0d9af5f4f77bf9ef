thermolio_unit_test(test_clients_view
  SOURCES ClientQueueTest.cpp ModelStoreTest.cpp HubTest.cpp UrlTextTest.cpp StaticFilesTest.cpp
          CommandRequestTest.cpp PageMessageTest.cpp ApiRouterTest.cpp
  LINK thermolio_client_view thermolio_client_view_server thermolio_common_fusion thermolio_common_mapio)
