#include "LoopbackDomain.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::dds::testing {
namespace {

// Three consecutive domain ids per process, 100..198: far from the default domain 0 that programs and
// integration tests use, and below Cyclone's maximum of 232.
uint32_t base_domain_id() { return 100 + 3 * static_cast<uint32_t>(::getpid() % 33); }

class LoopbackDomainEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    const std::string uri =
        "file://" + loopback_profile_path() + ",<Domain Id=\"" + std::to_string(test_domain_id()) + "\"/>";
    ASSERT_EQ(::setenv("CYCLONEDDS_URI", uri.c_str(), 1), 0);
  }
};

[[maybe_unused]] ::testing::Environment* const kLoopbackDomain =
    ::testing::AddGlobalTestEnvironment(new LoopbackDomainEnvironment);

}  // namespace

uint32_t test_domain_id() { return base_domain_id(); }
uint32_t profile_domain_id() { return base_domain_id() + 1; }
uint32_t spare_domain_id() { return base_domain_id() + 2; }
std::string loopback_profile_path() { return thermolio::test::source_path("deploy/cyclonedds/loopback.xml"); }

}  // namespace thermolio::dds::testing
