// thermolio-analyze: offline evaluation of recordings and trajectories. One subcommand per file; main()
// only parses and dispatches.
#include <CLI/CLI.hpp>
#include <vector>

#include "clients/analyze/AnomaliesCommand.hpp"
#include "clients/analyze/AlignCommand.hpp"
#include "clients/analyze/EpochsCommand.hpp"
#include "clients/analyze/ExportCommand.hpp"
#include "clients/analyze/FoxgloveCommand.hpp"
#include "clients/analyze/MergeCommand.hpp"
#include "clients/analyze/RenderCommand.hpp"
#include "clients/analyze/ReportCommand.hpp"
#include "clients/analyze/SegmentCommand.hpp"
#include "clients/analyze/SessionsCommand.hpp"
#include "clients/analyze/TrajCommand.hpp"
#include "common/util/Version.hpp"

int main(int argc, char** argv) {
  using namespace thermolio::analyze;
  CLI::App app{
      "thermolio-analyze: evaluate what the rig and the simulator produced; export and render the\n"
      "thermal map; make a recording viewable in Foxglove; list saved sessions; find thermal anomalies,\n"
      "structural components, register one session onto another, compare epochs across the day, fuse\n"
      "sessions from several viewpoints into one model, and write an inspection report.\n"
      "Exit codes: 0 ok, 1 an output could not be written, 2 bad usage or input (missing file, "
      "malformed line, no overlap)."};
  app.set_version_flag("--version", std::string(thermolio::util::software_version()));
  app.require_subcommand(1);
  const std::vector<Subcommand> commands{add_traj_command(app), add_export_command(app),
                                         add_render_command(app), add_foxglove_command(app),
                                         add_sessions_command(app), add_anomalies_command(app),
                                         add_segment_command(app), add_align_command(app),
                                         add_epochs_command(app), add_merge_command(app),
                                         add_report_command(app)};
  return thermolio::cli::run_subcommands(app, commands, "thermolio-analyze", argc, argv);
}
