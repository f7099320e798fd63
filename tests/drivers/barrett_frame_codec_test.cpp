// Barrett frame layouts, byte for byte (devices.md §A "Payloads").
#include <gtest/gtest.h>

#include <initializer_list>

#include "drivers/barrett/frame_codec.hpp"
#include "drivers/barrett/ids.hpp"
#include "drivers/barrett/properties.hpp"

namespace barrett = drivers::barrett;

namespace {

hal::CanFrame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  hal::CanFrame frame;
  frame.id = id;
  frame.dlc = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (std::uint8_t byte : bytes) {
    frame.data[i++] = byte;
  }
  return frame;
}

void expect_frame(const hal::CanFrame& actual, const hal::CanFrame& expected) {
  EXPECT_EQ(actual.id, expected.id);
  ASSERT_EQ(actual.dlc, expected.dlc);
  for (std::size_t i = 0; i < expected.dlc; ++i) {
    EXPECT_EQ(actual.data[i], expected.data[i]) << "byte " << i;
  }
  EXPECT_FALSE(actual.extended);
  EXPECT_FALSE(actual.remote);
}

}  // namespace

TEST(BarrettIds, ComposeHostToNodeGroupAndPuckReplies) {
  EXPECT_EQ(barrett::id_to_node(barrett::kNodeF1), 0x00Bu);
  EXPECT_EQ(barrett::id_to_group(barrett::kGroupHand), 0x405u);
  EXPECT_EQ(barrett::id_from_node_to_group(11, barrett::kGroupPropertyReply), 0x566u);
  EXPECT_EQ(barrett::id_from_node_to_group(14, barrett::kGroupPropertyReply), 0x5C6u);
  EXPECT_EQ(barrett::id_from_node_to_group(12, barrett::kGroupPositionReply), 0x583u);
  EXPECT_EQ(barrett::id_from_node_to_group(13, barrett::kGroupPositionReply), 0x5A3u);
}

TEST(BarrettIds, DecodeSplitsGroupFlagSenderAndReceiver) {
  const barrett::DecodedId id = barrett::decode_id(0x5A6);
  EXPECT_TRUE(id.to_group);
  EXPECT_EQ(id.from_node, 13);
  EXPECT_EQ(id.to, 6);
  const barrett::DecodedId direct = barrett::decode_id(0x00E);
  EXPECT_FALSE(direct.to_group);
  EXPECT_EQ(direct.from_node, 0);
  EXPECT_EQ(direct.to, 14);
}

TEST(BarrettFrames, GetIsOneBytePropertyId) {
  expect_frame(barrett::encode_get(0x00B, 5), make_frame(0x00B, {0x05}));
}

TEST(BarrettFrames, Set16BitMatchesTheManualsStatExample) {
  expect_frame(barrett::encode_set(0x00B, 5, 2, barrett::ValueWidth::bits16),
               make_frame(0x00B, {0x85, 0x00, 0x02, 0x00}));
}

TEST(BarrettFrames, SetCommandMatchesTheManualsCmdExample) {
  expect_frame(barrett::encode_set(0x405, 29, 13, barrett::ValueWidth::bits16),
               make_frame(0x405, {0x9D, 0x00, 0x0D, 0x00}));
}

TEST(BarrettFrames, Set32BitIsLittleEndianInSixBytes) {
  expect_frame(barrett::encode_set(0x00C, 48, -2, barrett::ValueWidth::bits32),
               make_frame(0x00C, {0xB0, 0x00, 0xFE, 0xFF, 0xFF, 0xFF}));
  expect_frame(barrett::encode_set(0x00C, 48, 195000, barrett::ValueWidth::bits32),
               make_frame(0x00C, {0xB0, 0x00, 0xB8, 0xF9, 0x02, 0x00}));
}

TEST(BarrettFrames, PropertyReplyIsSignExtended) {
  const auto reply = barrett::decode_property_reply(make_frame(0x566, {0x85, 0x00, 0xFE, 0xFF}));
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->from_node, 11);
  EXPECT_EQ(reply->property_id, 5);
  EXPECT_EQ(reply->value, -2);
  const auto wide =
      barrett::decode_property_reply(make_frame(0x5C6, {0xB0, 0x00, 0x00, 0x00, 0x00, 0x80}));
  ASSERT_TRUE(wide.has_value());
  EXPECT_EQ(wide->value, INT32_MIN);
}

TEST(BarrettFrames, PropertyReplyRejectsOtherLengthsNonZeroByteOneAndWrongGroup) {
  EXPECT_FALSE(barrett::decode_property_reply(make_frame(0x566, {0x85, 0x00, 0x02})));
  EXPECT_FALSE(barrett::decode_property_reply(make_frame(0x566, {0x85, 0x01, 0x02, 0x00})));
  EXPECT_FALSE(barrett::decode_property_reply(make_frame(0x563, {0x85, 0x00, 0x02, 0x00})));
  EXPECT_FALSE(barrett::decode_property_reply(make_frame(0x00B, {0x85, 0x00, 0x02, 0x00})));
  EXPECT_FALSE(barrett::decode_property_reply(make_frame(0x566, {0x05, 0x00, 0x02, 0x00})));
  hal::CanFrame extended = make_frame(0x566, {0x85, 0x00, 0x02, 0x00});
  extended.extended = true;
  EXPECT_FALSE(barrett::decode_property_reply(extended));
}

TEST(BarrettFrames, PackedPositionAtTheRangeExtremes) {
  const auto max = barrett::decode_packed_position(make_frame(0x563, {0x1F, 0xFF, 0xFF}));
  ASSERT_TRUE(max.has_value());
  EXPECT_EQ(max->motor_counts, (1 << 21) - 1);
  EXPECT_FALSE(max->joint_counts.has_value());
  const auto min = barrett::decode_packed_position(make_frame(0x563, {0x20, 0x00, 0x00}));
  ASSERT_TRUE(min.has_value());
  EXPECT_EQ(min->motor_counts, -(1 << 21));
}

TEST(BarrettFrames, PackedPositionNegativeValuesAndTopBitsMasked) {
  // -1 as 22 bits is 0x3FFFFF; with bit 7 set (the emulator's choice) or
  // both top bits set, the value must not change.
  for (int top : {0x00, 0x80, 0x40, 0xC0}) {
    const auto position = barrett::decode_packed_position(
        make_frame(0x583, {static_cast<std::uint8_t>(0x3F | top), 0xFF, 0xFF}));
    ASSERT_TRUE(position.has_value());
    EXPECT_EQ(position->from_node, 12);
    EXPECT_EQ(position->motor_counts, -1) << "top bits " << top;
  }
  const auto fully_closed = barrett::decode_packed_position(make_frame(0x563, {0x83, 0x09, 0xC7}));
  ASSERT_TRUE(fully_closed.has_value());
  EXPECT_EQ(fully_closed->motor_counts, 199111);
}

TEST(BarrettFrames, PackedPositionWithJointEncoder) {
  const auto position =
      barrett::decode_packed_position(make_frame(0x5A3, {0x00, 0x01, 0x00, 0xBF, 0xFF, 0xFE}));
  ASSERT_TRUE(position.has_value());
  EXPECT_EQ(position->from_node, 13);
  EXPECT_EQ(position->motor_counts, 256);
  ASSERT_TRUE(position->joint_counts.has_value());
  EXPECT_EQ(*position->joint_counts, -2);
}

TEST(BarrettFrames, PackedPositionRejectsOtherLengths) {
  EXPECT_FALSE(barrett::decode_packed_position(make_frame(0x563, {0x00, 0x01})));
  EXPECT_FALSE(barrett::decode_packed_position(make_frame(0x563, {0x00, 0x01, 0x02, 0x03})));
}

TEST(BarrettFrames, PackedPositionFieldRoundTripsThroughTheEncoder) {
  for (std::int32_t counts : {0, 1, -1, 199111, -35840, (1 << 21) - 1, -(1 << 21)}) {
    hal::CanFrame frame = make_frame(0x563, {0, 0, 0});
    barrett::encode_packed_position_field(counts, 0x80, frame.data.data());
    const auto decoded = barrett::decode_packed_position(frame);
    ASSERT_TRUE(decoded.has_value());
    EXPECT_EQ(decoded->motor_counts, counts);
  }
}

TEST(BarrettFrames, PackedTorqueLayoutIsMsbFirstAfterTheHeader) {
  // Slots 1, -1, 8191, -8192 -> saturated to -8191 for the last.
  const hal::CanFrame frame = barrett::encode_packed_torque(0x405, {1, -1, 8191, -9000});
  // 14-bit fields: 0x0001, 0x3FFF, 0x1FFF, 0x2001 -> 56-bit big-endian value.
  expect_frame(frame, make_frame(0x405, {0xAA, 0x00, 0x07, 0xFF, 0xF7, 0xFF, 0xE0, 0x01}));
  const auto decoded = barrett::decode_packed_torque(frame);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ((*decoded)[0], 1);
  EXPECT_EQ((*decoded)[1], -1);
  EXPECT_EQ((*decoded)[2], 8191);
  EXPECT_EQ((*decoded)[3], -8191);
}

TEST(BarrettProperties, ModernTableMatchesDevicesMd) {
  const barrett::PropertyTable table = barrett::property_table_for_version(175);
  EXPECT_EQ(table.id(barrett::Property::stat), 5);
  EXPECT_EQ(table.id(barrett::Property::p), 48);
  EXPECT_EQ(table.id(barrett::Property::hold), 77);
  EXPECT_EQ(table.id(barrett::Property::jp), 96);
  EXPECT_EQ(table.id(barrett::Property::tact), 106);
  EXPECT_EQ(table.id(barrett::Property::ihit), 108);
  EXPECT_EQ(table.property_of(25), barrett::Property::sg);
  EXPECT_EQ(barrett::property_name(barrett::Property::tstop), "TSTOP");
}

TEST(BarrettProperties, OlderFirmwareDiffersWhereDevicesMdSays) {
  EXPECT_EQ(barrett::property_table_for_version(131).id(barrett::Property::hold), 94);
  EXPECT_FALSE(barrett::property_table_for_version(141).id(barrett::Property::tact));
  EXPECT_EQ(barrett::property_table_for_version(142).id(barrett::Property::tact), 106);
  EXPECT_FALSE(barrett::property_table_for_version(174).id(barrett::Property::ihit));
  const barrett::PropertyTable ancient = barrett::property_table_for_version(60);
  EXPECT_EQ(ancient.id(barrett::Property::p), 26);
  EXPECT_EQ(ancient.id(barrett::Property::stat), 5);
  EXPECT_FALSE(ancient.id(barrett::Property::mode)) << "unknown below VERS 61: not guessed";
}

TEST(BarrettProperties, ThirtyTwoBitProperties) {
  for (auto property : {barrett::Property::p, barrett::Property::dp, barrett::Property::e,
                        barrett::Property::ot, barrett::Property::ct, barrett::Property::m,
                        barrett::Property::cts, barrett::Property::jp}) {
    EXPECT_TRUE(barrett::is_32_bit(property)) << barrett::property_name(property);
  }
  EXPECT_FALSE(barrett::is_32_bit(barrett::Property::stat));
  EXPECT_FALSE(barrett::is_32_bit(barrett::Property::mode));
}
