# thermolio-analyze report's pieces: HTML escaping and embedding, the statistics and run facts it shows, the
# projection it marks anomalies with, the browser lookup, which thermal frame shows an anomaly, and a whole
# document from a made-up session.
thermolio_unit_test(test_clients_analyze_report
  SOURCES HtmlWriterTest.cpp ReportFactsTest.cpp ReportImagesTest.cpp ReportDocumentTest.cpp AnomalyFramesTest.cpp
  LINK thermolio_analyze_report)
