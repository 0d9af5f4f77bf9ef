# fuzz_ply_reader: arbitrary bytes through mapio::parse_ply (the reader of `--cloud FILE.ply`).
#   ninja -C build-fuzz fuzz_ply_reader
#   build-fuzz/bin/fuzz_ply_reader -max_total_time=120 -dict=tests/fuzz/mapio/ply.dict /tmp/ply-corpus tests/fuzz/mapio/corpus
# PlyReader.cpp is self-contained (no PCL), so it is compiled into the target itself, instrumented.
# corpus/ holds the committed seeds: files of write_ply (binary, with and without colours) and hand-made
# ascii / big-endian ones.
find_package(Eigen3 REQUIRED)
thermolio_fuzz_target(fuzz_ply_reader
  SOURCES fuzz_ply_reader.cpp ${THERMOLIO_SOURCE_DIR}/common/mapio/PlyReader.cpp
  LINK Eigen3::Eigen)
target_include_directories(fuzz_ply_reader PRIVATE ${THERMOLIO_SOURCE_DIR})
