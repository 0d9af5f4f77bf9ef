// thermolio-test-thermal-images: the thermolio/thermal_image messages of a recording as files, so an
// integration test can read the images with its own decoder. Writes OUT_DIR/NNNN.png (or .jpeg) per message
// and prints one JSON object per message to stdout:
//   {"file", "device_id", "stamp_ns", "log_time_ns", "frame_number", "width", "height", "encoding",
//    "min_temperature_c", "max_temperature_c", "bytes"}
//   thermolio-test-thermal-images RECORDING.mcap --out OUT_DIR
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "common/dds/Cdr.hpp"
#include "common/mcap/McapReader.hpp"

using namespace thermolio;

int main(int argc, char** argv) {
  CLI::App app{"Write the thermal_image messages of a recording as image files (integration tests)"};
  std::string recording, out_dir;
  app.add_option("recording", recording)->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir)->required();
  CLI11_PARSE(app, argc, argv);
  try {
    std::filesystem::create_directories(out_dir);
    const mcap::McapReader reader(recording);
    std::set<std::uint16_t> channels;
    for (const auto& [id, channel] : reader.channels()) {
      if (channel.topic == "thermolio/thermal_image") channels.insert(id);
    }
    mcap::MessageCursor cursor = reader.messages();
    int index = 0;
    while (const mcap::MessageView* m = cursor.next()) {
      if (!channels.count(m->channel_id)) continue;
      const auto* begin = reinterpret_cast<const uint8_t*>(m->data.data());
      const auto image = dds::decode_cdr<thermolio_msg_ThermalImage>(
          std::span(begin, m->data.size()), recording + " message " + std::to_string(index));
      const std::string encoding(dds::view(image->encoding));
      char name[32];
      std::snprintf(name, sizeof(name), "%04d.%s", index++, encoding.c_str());
      const std::filesystem::path file = std::filesystem::path(out_dir) / name;
      const auto data = dds::elements(image->data);
      std::ofstream(file, std::ios::binary)
          .write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size()));
      nlohmann::json j{{"file", file.string()},
                       {"device_id", std::string(dds::view(image->device_id))},
                       {"stamp_ns", image->stamp_ns},
                       {"log_time_ns", m->log_time_ns},
                       {"frame_number", image->frame_number},
                       {"width", image->width},
                       {"height", image->height},
                       {"encoding", encoding},
                       {"min_temperature_c", image->min_temperature_c},
                       {"max_temperature_c", image->max_temperature_c},
                       {"bytes", data.size()}};
      std::printf("%s\n", j.dump().c_str());
    }
    if (!cursor.error().empty()) {
      std::fprintf(stderr, "thermolio-test-thermal-images: %s\n", cursor.error().c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-test-thermal-images: %s\n", e.what());
    return 1;
  }
  return 0;
}
