# thermolio-analyze: offline evaluation of what the rig and the simulator produced, one subcommand per
# file (TrajCommand: `traj`, ExportCommand: `export`, RenderCommand: `render`, FoxgloveCommand: `foxglove`,
# SessionsCommand: `sessions`, AnomaliesCommand: `anomalies`, SegmentCommand: `segment`, AlignCommand: `align`,
# EpochsCommand: `epochs`, ReportCommand: `report`, MergeCommand: `merge`).
# The maths live in trajectory/ (pure computation, no I/O but file reading), the plot beside them in its own
# target so only it pulls OpenCV.
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs freetype)

thermolio_library(thermolio_analyze_trajectory
  SOURCES
    trajectory/TumTrajectory.cpp
    trajectory/Association.cpp
    trajectory/Alignment.cpp
    trajectory/ErrorStatistics.cpp
    trajectory/AbsoluteError.cpp
    trajectory/RelativeError.cpp
    trajectory/EndDrift.cpp
    trajectory/DegenerateDrift.cpp
    trajectory/Evaluation.cpp
    trajectory/EvaluationReport.cpp
  PUBLIC_LINK thermolio_common_util Eigen3::Eigen nlohmann_json::nlohmann_json)

thermolio_library(thermolio_analyze_plot
  SOURCES trajectory/TrajectoryPlot.cpp
  PUBLIC_LINK thermolio_analyze_trajectory thermolio_common_config
  PRIVATE_LINK opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(thermolio_analyze_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Where export and render read the map from (saved map, PLY, a recording's map tiles).
thermolio_library(thermolio_analyze_map
  SOURCES map/MapInput.cpp
  PUBLIC_LINK thermolio_common_fusion
  PRIVATE_LINK thermolio_common_mapio thermolio_common_mcap thermolio_common_dds)

# The sessions an analysis command takes (--session, --site), loaded and checked together, their maps, and
# the anomalies on a session's map (`anomalies` and `report` find the same).
thermolio_library(thermolio_analyze_session
  SOURCES session/SessionInputs.cpp session/SessionAnomalies.cpp session/AnomalyJson.cpp
  PUBLIC_LINK thermolio_common_session thermolio_common_fusion thermolio_common_anomaly CLI11::CLI11
              nlohmann_json::nlohmann_json)

# The structural segmentation of a map (`segment`): a plain class over voxels, no I/O. PCL only in
# PclRegions.cpp (its headers SYSTEM, so their warnings stay out of -Werror).
find_package(PCL 1.10 REQUIRED COMPONENTS common segmentation search kdtree features filters sample_consensus)
thermolio_library(thermolio_analyze_segment
  SOURCES
    segment/VoxelCells.cpp
    segment/PclRegions.cpp
    segment/StructureRules.cpp
    segment/WindowFinder.cpp
    segment/ComponentStats.cpp
    segment/SurfaceSegmenter.cpp
    segment/AnomaliesOnGlass.cpp
  PUBLIC_LINK thermolio_common_fusion thermolio_common_geometry thermolio_common_config thermolio_common_anomaly
              Eigen3::Eigen
  PRIVATE_LINK ${PCL_LIBRARIES})
target_include_directories(thermolio_analyze_segment SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

# Sessions of one structure at different times of day compared in one grid (`epochs`): plain classes, no I/O
# but the transform file; the curves' plot beside them in its own target so only it pulls OpenCV.
thermolio_library(thermolio_analyze_epochs
  SOURCES
    epochs/TransformFile.cpp
    epochs/EpochGrid.cpp
    epochs/EpochStatistics.cpp
  PUBLIC_LINK thermolio_common_fusion thermolio_common_geometry thermolio_common_config Eigen3::Eigen
  PRIVATE_LINK nlohmann_json::nlohmann_json)

thermolio_library(thermolio_analyze_epochs_plot
  SOURCES epochs/CurvesPlot.cpp
  PUBLIC_LINK thermolio_analyze_epochs thermolio_common_config
  PRIVATE_LINK opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(thermolio_analyze_epochs_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The epochs analysis as one call over loaded sessions (`epochs` and the report's epochs section): the
# sessions ordered and taken into one frame, gridded, segmented, compared; and its files (clouds, renderings,
# cells.csv, the curves' plot) and JSON.
thermolio_library(thermolio_analyze_epochs_analysis
  SOURCES epochs/EpochsAnalysis.cpp epochs/EpochsOutputs.cpp
  PUBLIC_LINK thermolio_analyze_epochs thermolio_analyze_epochs_plot thermolio_analyze_segment
              thermolio_analyze_session thermolio_common_session thermolio_common_render thermolio_common_mapio
              nlohmann_json::nlohmann_json)

# Foxglove's message types beside ours (`foxglove`): conversions, their serialisation (idl/foxglove.idl) and the
# file-to-file copy.
thermolio_library(thermolio_analyze_foxglove
  SOURCES
    foxglove/FoxgloveCdr.cpp
    foxglove/Transforms.cpp
    foxglove/PointCloudPacking.cpp
    foxglove/ImageConversion.cpp
    foxglove/MapAccumulator.cpp
    foxglove/TrajectoryAccumulator.cpp
    foxglove/FoxgloveConverter.cpp
    foxglove/FoxgloveRecording.cpp
  PUBLIC_LINK thermolio_common_codec thermolio_common_dds thermolio_idl
  PRIVATE_LINK thermolio_foxglove_idl thermolio_common_mcap Eigen3::Eigen)

# Registration of one session onto another (`align`, issue 13 section 2): one stage per file in align/, the
# pipeline (SessionAligner) only wires them. PCL (normals, FPFH, kd-trees, GICP) stays inside this target's
# .cpp files: its include folders are private, and SYSTEM keeps their warnings out of -Werror.
find_package(PCL 1.10 REQUIRED COMPONENTS common features registration search kdtree filters sample_consensus)
thermolio_library(thermolio_analyze_align
  SOURCES
    align/AlignCloud.cpp
    align/CloudNormals.cpp
    align/GlobalSearch.cpp
    align/FineRegistration.cpp
    align/SurfaceAgreement.cpp
    align/FreeSpaceCheck.cpp
    align/AlignmentAcceptance.cpp
    align/SessionAligner.cpp
  PUBLIC_LINK thermolio_analyze_trajectory thermolio_common_fusion thermolio_common_geometry
              thermolio_common_config Eigen3::Eigen
  PRIVATE_LINK ${PCL_LIBRARIES})
target_include_directories(thermolio_analyze_align SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

# Sessions of one structure from several viewpoints fused into one model (`merge`, issue 13 section 4): plain
# classes without I/O, one stage per file in merge/, SessionMerger only wires them. No PCL.
thermolio_library(thermolio_analyze_merge
  SOURCES
    merge/SurfacePatches.cpp
    merge/ViewCoverage.cpp
    merge/ViewFusion.cpp
    merge/MergedMap.cpp
    merge/AnomalyPersistence.cpp
    merge/SessionMerger.cpp
  PUBLIC_LINK thermolio_analyze_session thermolio_common_fusion thermolio_common_geometry thermolio_common_anomaly
              thermolio_common_config Eigen3::Eigen)

# The inspection report (`report`): gathering a session's results, its images (renderings, histograms, the
# best thermal frame of each anomaly from the session's recording), the epochs' figures of several sessions,
# the HTML and the PDF printed by Chromium. OpenCV in the image files only.
thermolio_library(thermolio_analyze_report
  SOURCES
    report/HtmlWriter.cpp
    report/PlotText.cpp
    report/TemperatureStats.cpp
    report/TemperatureHistogram.cpp
    report/RunFacts.cpp
    report/ReportText.cpp
    report/ReportViews.cpp
    report/AnomalyFrames.cpp
    report/SessionReport.cpp
    report/EpochsSection.cpp
    report/ReportSections.cpp
    report/PdfPrinter.cpp
  PUBLIC_LINK thermolio_analyze_session thermolio_analyze_segment thermolio_analyze_epochs_analysis
              thermolio_analyze_trajectory thermolio_common_anomaly thermolio_common_render thermolio_common_rig
              thermolio_common_camera thermolio_common_fusion thermolio_common_radiometry thermolio_common_mapio thermolio_common_config Eigen3::Eigen
  PRIVATE_LINK thermolio_common_util thermolio_common_mcap thermolio_common_recording thermolio_common_dds
               yaml-cpp nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs opencv_freetype)
target_include_directories(thermolio_analyze_report SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

thermolio_program(thermolio-analyze
  SOURCES main.cpp TrajCommand.cpp ExportCommand.cpp RenderCommand.cpp MapCommandOptions.cpp FoxgloveCommand.cpp
          SessionsCommand.cpp AnomaliesCommand.cpp SegmentCommand.cpp AlignCommand.cpp EpochsCommand.cpp
          ReportCommand.cpp MergeCommand.cpp JsonFile.cpp
  LINK thermolio_analyze_trajectory thermolio_analyze_segment thermolio_analyze_session thermolio_analyze_align
       thermolio_analyze_plot thermolio_analyze_map thermolio_analyze_foxglove thermolio_analyze_epochs
       thermolio_analyze_epochs_plot thermolio_analyze_epochs_analysis thermolio_analyze_report thermolio_analyze_merge
       thermolio_common_mapio thermolio_common_session thermolio_common_anomaly
       thermolio_common_render thermolio_common_config thermolio_common_util thermolio_client_cli CLI11::CLI11
       nlohmann_json::nlohmann_json)
