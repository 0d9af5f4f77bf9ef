// The Cyclone DDS profiles in deploy/cyclonedds/ as the installed Cyclone (0.10) reads them.
//
// What this checks: Cyclone parses each file (it rejects unknown elements and bad values, so a typo or a
// setting of another Cyclone release fails here), expands its ${...} variables, finds the interface it
// names, gets the socket buffers it requires, and creates a participant with it. For wifi-unicast.xml
// it also checks that discovery works with multicast off: two domains of this process, made to look like
// one domain on the network, find each other by unicast over loopback.
// What it cannot check here: multicast discovery of lan.xml between hosts, and behaviour on real Wi-Fi.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "common/dds/Entity.hpp"
#include "common/dds/Participant.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::dds {
namespace {

// Domain ids private to this test, each test its own (ctest may run them in parallel): above the ranges
// the other DDS tests draw from (tests/unit/common/dds 100..198, tests/integration 1..200).
constexpr dds_domainid_t kLoopbackDomain = 210;
constexpr dds_domainid_t kLanDomain = 211;
constexpr dds_domainid_t kWifiDomain = 212;
constexpr dds_domainid_t kBrokenDomain = 213;
constexpr dds_domainid_t kWifiNoPeersDomain = 214;
constexpr dds_domainid_t kWifiDiscoveryDomainA = 215;
constexpr dds_domainid_t kWifiDiscoveryDomainB = 216;
constexpr dds_domainid_t kWifiDiscoveryOnWire = 217;  // both of the above appear as this one
constexpr uint32_t kLayerDomain = 218;

std::string profile_path(const std::string& name) {
  return thermolio::test::source_path("deploy/cyclonedds/" + name);
}
std::string file_uri(const std::string& path) { return "file://" + path; }

// Sets (or unsets) an environment variable for the lifetime of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// What wifi-unicast.xml needs from the environment to run on loopback.
struct WifiOnLoopback {
  ScopedEnv peers{"THERMOLIO_PEERS", "127.0.0.1"};
  ScopedEnv interface { "THERMOLIO_DDS_INTERFACE", "lo" };
};

// lan.xml and wifi-unicast.xml require a 2 MiB receive buffer, which Linux grants only with
// net.core.rmem_max >= 1 MiB. On a host without that the profiles rightly refuse to start; that is a
// property of the host (deploy/cyclonedds/README.md), not of the XML, so those tests are skipped.
bool host_allows_receive_buffer() {
  std::ifstream in("/proc/sys/net/core/rmem_max");
  long long rmem_max = 0;
  return !(in >> rmem_max) || rmem_max >= 1024 * 1024;
}
#define SKIP_UNLESS_BUFFERS_ALLOWED()                                                                     \
  if (!host_allows_receive_buffer())                                                                      \
  GTEST_SKIP() << "net.core.rmem_max < 1 MiB: the profile's 2 MiB receive buffer cannot be granted here " \
                  "(see deploy/cyclonedds/README.md)"

// Creates the domain from `config` (a URI list as in CYCLONEDDS_URI) and a participant in it. The domain
// must be created by this call: if it already existed, Cyclone would use the old configuration.
struct DomainWithParticipant {
  Entity domain;
  Entity participant;
};
DomainWithParticipant create(dds_domainid_t id, const std::string& config) {
  DomainWithParticipant d;
  const dds_entity_t domain = dds_create_domain(id, config.c_str());
  EXPECT_GT(domain, 0) << "Cyclone rejected " << config << ": " << dds_strretcode(domain);
  if (domain <= 0) return d;
  d.domain = Entity(domain);
  const dds_entity_t participant = dds_create_participant(id, nullptr, nullptr);
  EXPECT_GT(participant, 0) << "no participant with " << config << ": " << dds_strretcode(participant);
  if (participant > 0) d.participant = Entity(participant);
  return d;
}

TEST(DdsProfiles, LoopbackIsAccepted) {
  const auto d = create(kLoopbackDomain, file_uri(profile_path("loopback.xml")));
  EXPECT_TRUE(d.participant);
}

TEST(DdsProfiles, LanIsAccepted) {
  SKIP_UNLESS_BUFFERS_ALLOWED();
  // autodetermine takes whatever interface this host rates best (loopback if there is no other).
  const auto d = create(kLanDomain, file_uri(profile_path("lan.xml")));
  EXPECT_TRUE(d.participant);
}

TEST(DdsProfiles, WifiUnicastIsAcceptedWithPeersAndInterfaceFromTheEnvironment) {
  SKIP_UNLESS_BUFFERS_ALLOWED();
  const WifiOnLoopback env;
  const auto d = create(kWifiDomain, file_uri(profile_path("wifi-unicast.xml")));
  EXPECT_TRUE(d.participant);
}

TEST(DdsProfiles, WifiUnicastRefusesToStartWithoutPeers) {
  const ScopedEnv peers("THERMOLIO_PEERS", nullptr);
  const ScopedEnv interface("THERMOLIO_DDS_INTERFACE", "lo");
  const dds_entity_t domain =
      dds_create_domain(kWifiNoPeersDomain, file_uri(profile_path("wifi-unicast.xml")).c_str());
  EXPECT_LT(domain, 0) << "an unset THERMOLIO_PEERS must stop Cyclone, not leave it discovering nobody";
  if (domain > 0) (void)dds_delete(domain);
}

// The acceptance tests above mean something only if Cyclone rejects a broken profile: one of ours with
// a misspelt element must fail.
TEST(DdsProfiles, AMisspeltElementIsRejected) {
  std::ifstream in(profile_path("lan.xml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string anchor = "<AllowMulticast>";
  const size_t at = xml.find(anchor);
  ASSERT_NE(at, std::string::npos);
  xml.insert(at, "<AllowMultycast>true</AllowMultycast>");
  const std::filesystem::path broken = std::filesystem::temp_directory_path() /
                                       ("thermolio-broken-profile-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(broken) << xml;
  const dds_entity_t domain = dds_create_domain(kBrokenDomain, file_uri(broken.string()).c_str());
  std::filesystem::remove(broken);
  EXPECT_LT(domain, 0);
  if (domain > 0) (void)dds_delete(domain);
}

// Whether `reader` (a DCPSParticipant reader) has seen the participant `guid` alive.
bool has_discovered(dds_entity_t reader, const dds_guid_t& guid) {
  void* samples[32] = {};
  dds_sample_info_t infos[32];
  const dds_return_t n = dds_read(reader, samples, infos, 32, 32);
  if (n < 0) return false;
  bool found = false;
  for (dds_return_t i = 0; i < n; ++i) {
    const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
    found = found || (infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE &&
                      std::memcmp(p->key.v, guid.v, sizeof(guid.v)) == 0);
  }
  (void)dds_return_loan(reader, samples, n);
  return found;
}

TEST(DdsProfiles, WifiUnicastDiscoversWithoutMulticast) {
  SKIP_UNLESS_BUFFERS_ALLOWED();
  const WifiOnLoopback env;
  // Two domains of one process only meet over the network (the profile leaves loopback as the only
  // interface and multicast off), and ExternalDomainId makes them one domain there.
  const std::string config = file_uri(profile_path("wifi-unicast.xml")) + ",<Discovery><ExternalDomainId>" +
                             std::to_string(kWifiDiscoveryOnWire) + "</ExternalDomainId></Discovery>";
  const auto a = create(kWifiDiscoveryDomainA, config);
  const auto b = create(kWifiDiscoveryDomainB, config);
  ASSERT_TRUE(a.participant && b.participant);
  const Entity seen_by_a(
      dds_create_reader(a.participant.get(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr));
  ASSERT_TRUE(seen_by_a);

  dds_guid_t guid_b;
  ASSERT_GE(dds_get_guid(b.participant.get(), &guid_b), 0);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  bool found = false;
  while (!(found = has_discovered(seen_by_a.get(), guid_b)) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(found) << "domain " << kWifiDiscoveryDomainA << " did not discover the participant of domain "
                     << kWifiDiscoveryDomainB << " by unicast within 10 s";
}

// The path our programs take for --dds-profile: Participant creates the domain from the file.
TEST(DdsProfiles, ParticipantTakesAProfilePath) {
  SKIP_UNLESS_BUFFERS_ALLOWED();
  ParticipantConfig config;
  config.domain_id = kLayerDomain;
  config.profile_path = profile_path("lan.xml");
  const Participant participant(config);
  EXPECT_EQ(participant.domain_id(), kLayerDomain);
}

}  // namespace
}  // namespace thermolio::dds
