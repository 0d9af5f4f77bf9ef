#pragma once
// Every test of this executable runs in a DDS domain of its own on loopback: LoopbackDomain.cpp sets
// CYCLONEDDS_URI (deploy/cyclonedds/loopback.xml plus a domain id derived from the process id) before any
// participant exists, so parallel ctest processes never see each other's samples.
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/Reader.hpp"

namespace thermolio::dds::testing {

// The domain of participants created without a domain id (the one in CYCLONEDDS_URI).
uint32_t test_domain_id();
// A second domain, never created through CYCLONEDDS_URI: for participants made from a profile file.
uint32_t profile_domain_id();
// A third one, for profiles expected to fail.
uint32_t spare_domain_id();
std::string loopback_profile_path();

// Polls `condition` until it holds or `timeout` passes; returns its last value.
template <class Condition>
bool eventually(Condition condition, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return condition();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Takes from `reader` until `count` samples with valid data arrived or `timeout` passed.
template <Sample T>
std::vector<Received<T>> take_valid(Reader<T>& reader, size_t count,
                                    std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  std::vector<Received<T>> out;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (out.size() < count && std::chrono::steady_clock::now() < deadline) {
    reader.wait(std::chrono::milliseconds(50));
    for (auto& r : reader.take()) {
      if (r.meta.valid_data) out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace thermolio::dds::testing
