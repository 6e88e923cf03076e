// docs/protocol.md quotes frames made by this code and the message table:
// these tests rebuild them and fail if the document has drifted.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "firmware_frames.hpp"
#include "terraclean/firmware/messages.hpp"

namespace {

using namespace terraclean::firmware;
using terraclean::test::Bytes;
using terraclean::test::encode;
using terraclean::test::hex;

std::string protocol_doc() {
  std::ifstream in(std::string(TERRACLEAN_EXAMPLES_DIR) + "/../docs/protocol.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The documented example key: bytes 0x00, 0x01, ..., 0x1f.
SigningKey example_key() {
  SigningKey key;
  for (std::size_t i = 0; i < kSigningKeySize; ++i) {
    key.bytes[i] = static_cast<std::uint8_t>(i);
  }
  return key;
}

/// The documented example timestamp: 2024-06-01 00:00:00 UTC.
constexpr std::uint64_t kExampleTimestamp = (1717200000ull - 1420070400ull) * kSigningTicksPerSecond;

struct Vector {
  const char* name;
  Bytes frame;
};

std::vector<Vector> vectors() {
  std::vector<Vector> out;
  {
    FrameWriter pc(255);
    pc.set_next_sequence(7);
    WheelSpeedCommand command;
    command.left = 0.25f;
    command.right = 0.2f;
    out.push_back({"WHEEL_SPEED left 0.25 m/s, right 0.2 m/s, seq 7, from the PC", encode(pc, command)});
    out.push_back({"STOP reason 0, seq 8, from the PC", encode(pc, StopCommand{})});
  }
  {
    FrameWriter robot(1);
    Acknowledgement ack;
    ack.message_id = 2;
    ack.sequence = 8;
    out.push_back({"ACK of STOP seq 8, accepted, seq 0, from the robot", encode(robot, ack)});
    Telemetry telemetry;
    telemetry.time_ms = 60000;
    telemetry.left_ticks = 4000;
    telemetry.right_ticks = 4100;
    telemetry.x = 1.0f;
    telemetry.y = 0.125f;
    telemetry.theta = 0.5f;
    telemetry.left_speed = 0.25f;
    telemetry.right_speed = 0.25f;
    telemetry.battery_mv = 7400;
    telemetry.status = status::kHostAlive;
    telemetry.last_command_seq = 7;
    out.push_back({"TELEMETRY, seq 1, from the robot", encode(robot, telemetry)});
  }
  {
    FrameWriter pc(255);
    pc.enable_signing(example_key(), 1);
    WheelSpeedCommand command;
    command.left = 0.1f;
    command.right = 0.1f;
    out.push_back({"signed WHEEL_SPEED 0.1 m/s, seq 0, link 1, key 00..1f, 2024-06-01",
                   encode(pc, command, kExampleTimestamp)});
  }
  return out;
}

std::string table_row(const MessageInfo& info) {
  char row[96];
  std::snprintf(row, sizeof row, "| %s | %u | %u | 0x%02x |", info.name, static_cast<unsigned>(info.id),
                static_cast<unsigned>(info.payload_size), static_cast<unsigned>(info.crc_extra));
  return row;
}

TEST(ProtocolDoc, QuotesTheExampleFrames) {
  const std::string doc = protocol_doc();
  ASSERT_FALSE(doc.empty()) << "docs/protocol.md not found";
  for (const Vector& vector : vectors()) {
    EXPECT_NE(doc.find(hex(vector.frame)), std::string::npos)
        << "docs/protocol.md lacks the frame \"" << vector.name << "\":\n    " << hex(vector.frame);
  }
}

TEST(ProtocolDoc, ListsEveryMessageWithItsCrcExtra) {
  const std::string doc = protocol_doc();
  std::size_t count = 0;
  const MessageInfo* table = message_table(count);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_NE(doc.find(table_row(table[i])), std::string::npos)
        << "docs/protocol.md lacks the row\n" << table_row(table[i]);
  }
}

TEST(ProtocolDoc, ExampleFramesDecode) {
  for (const Vector& vector : vectors()) {
    FrameDecoder decoder;
    decoder.signing();
    const auto events = terraclean::test::feed(decoder, vector.frame);
    EXPECT_EQ(events, std::vector<DecodeStatus>{DecodeStatus::kFrame}) << vector.name;
  }
  FrameDecoder signed_decoder;
  signed_decoder.signing().enable(example_key());
  EXPECT_EQ(terraclean::test::feed(signed_decoder, vectors().back().frame),
            std::vector<DecodeStatus>{DecodeStatus::kFrame});
}

}  // namespace
