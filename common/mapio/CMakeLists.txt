# thermolio_common_mapio: exports of the thermal voxel map (issue 5): colormaps, PLY (write and read), PCD
# (through PCL, in PcdWriter.cpp only), LAS 1.4 (by hand), CSV, and write_cloud by extension.
find_package(Eigen3 REQUIRED)
find_package(PCL 1.10 REQUIRED COMPONENTS common io)
thermolio_library(thermolio_common_mapio
  SOURCES
    CloudWriter.cpp
    Colormap.cpp
    CsvWriter.cpp
    ExportCommon.cpp
    LasWriter.cpp
    PcdWriter.cpp
    PlyReader.cpp
    PlyWriter.cpp
  PUBLIC_LINK thermolio_common_fusion Eigen3::Eigen
  PRIVATE_LINK thermolio_common_util ${PCL_LIBRARIES})
# PCL's headers only reach PcdWriter.cpp; SYSTEM keeps their warnings out of -Werror.
target_include_directories(thermolio_common_mapio SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
