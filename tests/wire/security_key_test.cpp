// The GUID prefix heads that DDS Security derives from our certificates' subjects, against the
// ones Fast DDS 2.9 put on the wire: participants authenticated with `uavcov certs` files for
// uav1 and uav2, captured on loopback with tshark (`-T fields -e rtps.guidPrefix`), 2026-12-17.
// The derivation is the subject's (O=uavcov, CN=<identity>), not the key's: any CA gives these.
#include "security.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace uavcov::wire {
namespace {

std::string hex(const IdentityKey& key) {
  std::string out;
  for (const std::uint8_t b : key) {
    char two[3];
    std::snprintf(two, sizeof two, "%02x", b);
    out += two;
  }
  return out;
}

TEST(IdentityKey, IsTheGuidPrefixHeadFastDdsGivesAParticipantWithThatCertificate) {
  EXPECT_EQ(hex(identity_key("uav1")), "afe080a7329a");
  EXPECT_EQ(hex(identity_key("uav2")), "e90e179e0555");
}

TEST(IdentityKey, DiffersBetweenIdentitiesAndHasTheTopBitSet) {
  EXPECT_NE(identity_key("uav1"), identity_key("uav10"));
  EXPECT_NE(identity_key("uav1"), identity_key("world"));
  for (const char* who : {"uav1", "uav7", "world", "monitor"}) EXPECT_GE(identity_key(who)[0], 0x80) << who;
}

}  // namespace
}  // namespace uavcov::wire
