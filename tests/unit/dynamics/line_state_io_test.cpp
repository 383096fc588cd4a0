// Unit: the byte record of a TensionLineState (dynamics/line_state_io): the documented
// little-endian layout, an exact round trip, and the named refusal of a record that does not
// belong to the line (magic, version, sizes, truncation).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/dynamics/line_state_io.hpp"

namespace cabledyn::dynamics {
namespace {

TensionLineState sample_state(bool with_anchors) {
  TensionLineState state;
  state.q = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0);
  state.v = Eigen::VectorXd::LinSpaced(6, -0.5, 0.5);
  state.a = Eigen::VectorXd::Constant(6, 1.0 / 3.0);
  state.a[2] = -0.0;
  state.a[3] = std::numeric_limits<double>::denorm_min();
  if (with_anchors) state.friction_anchors = Eigen::Vector4d(0.1, -0.2, 1e300, -7.25);
  return state;
}

std::string error_of(const std::vector<std::uint8_t>& blob, LineStateShape shape) {
  try {
    deserialize_line_state(blob, shape);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(LineStateIo, LayoutIsLittleEndianWithAVersionedHeader) {
  const std::vector<std::uint8_t> blob = serialize_line_state(sample_state(true));
  ASSERT_EQ(blob.size(), line_state_record_size({6, 4}));
  EXPECT_EQ(blob.size(), 16u + 8u * (18u + 4u + 3u));  // q v a, anchors, End-A element
  EXPECT_EQ(std::memcmp(blob.data(), "CDLS", 4), 0);
  EXPECT_EQ(blob[4], 3);  // version 3 (CONTROL's End-A element, a host's whole line), little-endian
  EXPECT_EQ(blob[5] | blob[6] | blob[7], 0);
  EXPECT_EQ(blob[8], 6);
  EXPECT_EQ(blob[12], 4);
  // q[0] = 1.0 = 0x3FF0000000000000, least significant byte first.
  const std::uint8_t one[8] = {0, 0, 0, 0, 0, 0, 0xF0, 0x3F};
  EXPECT_EQ(std::memcmp(blob.data() + 16, one, 8), 0);
}

TEST(LineStateIo, RoundTripIsBitExact) {
  for (const bool anchors : {false, true}) {
    const TensionLineState state = sample_state(anchors);
    const TensionLineState back = deserialize_line_state(serialize_line_state(state), {6, anchors ? 4 : 0});
    EXPECT_EQ(std::memcmp(back.q.data(), state.q.data(), 6 * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(back.v.data(), state.v.data(), 6 * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(back.a.data(), state.a.data(), 6 * sizeof(double)), 0);  // -0 and subnormals kept
    ASSERT_EQ(back.friction_anchors.size(), state.friction_anchors.size());
    if (anchors) {
      EXPECT_EQ(std::memcmp(back.friction_anchors.data(), state.friction_anchors.data(), 4 * sizeof(double)), 0);
    }
  }
}

TEST(LineStateIo, TheEndAElementLengthRoundTripsAndAnInvalidOneIsRefused) {
  TensionLineState state = sample_state(false);
  state.end_a_element = {true, 12.25, -0.125};
  const std::vector<std::uint8_t> blob = serialize_line_state(state);
  const TensionLineState back = deserialize_line_state(blob, {6, 0});
  EXPECT_TRUE(back.end_a_element.controlled);
  EXPECT_EQ(back.end_a_element.length, 12.25);
  EXPECT_EQ(back.end_a_element.rate, -0.125);
  state.end_a_element = {true, -1.0, 0.0};
  EXPECT_EQ(error_of(serialize_line_state(state), {6, 0}),
            "line state record: holds an invalid commanded length (flag, length, rate) (value: 1, -1, 0)");
}

TEST(LineStateIo, ConcatenatedRecordsAreReadOneByOne) {
  std::vector<std::uint8_t> blob;
  write_line_state(sample_state(true), blob);
  write_line_state(sample_state(false), blob);
  TensionLineState first, second;
  const std::size_t used = read_line_state(blob, {6, 4}, first);
  EXPECT_EQ(read_line_state(std::span(blob).subspan(used), {6, 0}, second), blob.size() - used);
  EXPECT_EQ(second.friction_anchors.size(), 0);
}

TEST(LineStateIo, ForeignRecordsAreRefusedByName) {
  std::vector<std::uint8_t> blob = serialize_line_state(sample_state(true));
  EXPECT_EQ(error_of(blob, {9, 6}), "line state record: holds 6 DOFs and 4 anchor values, the line needs 9 and 6");
  EXPECT_EQ(error_of({blob.begin(), blob.begin() + 40}, {6, 4}), "line state record: is truncated: 40 of 216 bytes");
  EXPECT_EQ(error_of({blob.begin(), blob.begin() + 10}, {6, 4}), "line state record: is truncated: 10 bytes, no header");
  std::vector<std::uint8_t> longer = blob;
  longer.push_back(0);
  EXPECT_EQ(error_of(longer, {6, 4}), "line state record: is followed by 1 unread bytes");
  std::vector<std::uint8_t> version = blob;
  version[4] = 1;
  EXPECT_EQ(error_of(version, {6, 4}), "line state record: has format version 1, this build reads 2 to 3");
  std::vector<std::uint8_t> magic = blob;
  magic[0] = 'X';
  EXPECT_EQ(error_of(magic, {6, 4}), "line state record: does not start with the magic \"CDLS\"");
  TensionLineState odd = sample_state(false);
  odd.friction_anchors = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(serialize_line_state(odd), InputError);
}

}  // namespace
}  // namespace cabledyn::dynamics
