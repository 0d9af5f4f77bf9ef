// Reads MCAP files with thermolio::mcap::McapReader and prints, as JSON, {file: {complete, topics}} in the
// format of write-foreign.mjs's expected-foreign.json, so files of the reference TypeScript writer can be
// checked against it. Also checks that iterating the messages gives the counts the reader reported.
// Usage: mcap_read_fixture FILE...          (exit 1 on any inconsistency)
//        mcap_read_fixture --recover IN OUT
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "common/mcap/McapReader.hpp"
#include "common/mcap/Recovery.hpp"

using namespace thermolio::mcap;

int main(int argc, char** argv) {
  try {
    if (argc == 4 && std::string(argv[1]) == "--recover") {
      const RecoveryReport r = recover(argv[2], argv[3]);
      std::fprintf(stderr, "recovered %llu messages in %llu chunks; input stopped: %s\n",
                   static_cast<unsigned long long>(r.statistics.message_count),
                   static_cast<unsigned long long>(r.chunks),
                   r.stop_reason.empty() ? "no" : r.stop_reason.c_str());
      return 0;
    }
    if (argc < 2) {
      std::fprintf(stderr, "usage: %s FILE... | --recover IN OUT\n", argv[0]);
      return 2;
    }
    int status = 0;
    std::printf("{\n");
    for (int i = 1; i < argc; ++i) {
      const McapReader reader(argv[i]);
      std::map<std::string, std::uint64_t> topics;
      for (const auto& [id, channel] : reader.channels()) topics[channel.topic] += 0;
      for (const auto& [id, count] : reader.statistics().channel_message_counts) {
        const auto channel = reader.channels().find(id);
        topics[channel == reader.channels().end() ? "<channel " + std::to_string(id) + ">"
                                                  : channel->second.topic] += count;
      }
      std::uint64_t iterated = 0;
      MessageCursor cursor = reader.messages();
      while (cursor.next() != nullptr) ++iterated;
      if (iterated != reader.statistics().message_count || !cursor.error().empty()) {
        std::fprintf(stderr, "%s: iterated %llu messages, statistics say %llu; %s\n", argv[i],
                     static_cast<unsigned long long>(iterated),
                     static_cast<unsigned long long>(reader.statistics().message_count),
                     cursor.error().c_str());
        status = 1;
      }
      std::printf("  \"%s\": {\"complete\": %s, \"topics\": {",
                  std::filesystem::path(argv[i]).filename().c_str(),
                  reader.status().complete() ? "true" : "false");
      bool first = true;
      for (const auto& [topic, count] : topics) {
        std::printf("%s\"%s\": %llu", first ? "" : ", ", topic.c_str(),
                    static_cast<unsigned long long>(count));
        first = false;
      }
      std::printf("}}%s\n", i + 1 < argc ? "," : "");
    }
    std::printf("}\n");
    return status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcap_read_fixture: %s\n", e.what());
    return 1;
  }
}
