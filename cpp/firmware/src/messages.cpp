// Payload packing of the robot link's messages; layouts in messages.hpp.

#include "terraclean/firmware/messages.hpp"

#include "terraclean/firmware/byte_order.hpp"
#include "terraclean/firmware/frame.hpp"

namespace terraclean::firmware {
namespace {

template <class Message>
constexpr MessageInfo info_of(const char* name) {
  return MessageInfo{Message::kId, Message::kPayloadSize, crc_extra_of(Message::kDefinition), name};
}

constexpr MessageInfo kMessages[] = {
    info_of<Heartbeat>("HEARTBEAT"), info_of<WheelSpeedCommand>("WHEEL_SPEED"),
    info_of<StopCommand>("STOP"),     info_of<ParamSet>("PARAM_SET"),
    info_of<Telemetry>("TELEMETRY"),  info_of<Acknowledgement>("ACK"),
};

static_assert(Telemetry::kPayloadSize <= kMaxPayload, "payload buffers are too small");

}  // namespace

const MessageInfo* find_message(std::uint8_t id) {
  for (const MessageInfo& info : kMessages) {
    if (static_cast<std::uint8_t>(info.id) == id) {
      return &info;
    }
  }
  return nullptr;
}

const MessageInfo* message_table(std::size_t& count) {
  count = sizeof kMessages / sizeof kMessages[0];
  return kMessages;
}

void pack(const Heartbeat& message, std::uint8_t* out) {
  put_u32(out + 0, message.uptime_ms);
  put_u8(out + 4, message.version);
}

void pack(const WheelSpeedCommand& message, std::uint8_t* out) {
  put_f32(out + 0, message.left);
  put_f32(out + 4, message.right);
  put_u16(out + 8, message.duration_ms);
  put_u8(out + 10, message.flags);
}

void pack(const StopCommand& message, std::uint8_t* out) { put_u8(out + 0, message.reason); }

void pack(const ParamSet& message, std::uint8_t* out) {
  put_f32(out + 0, message.max_wheel_speed);
  put_f32(out + 4, message.max_acceleration);
  put_u16(out + 8, message.watchdog_timeout_ms);
}

void pack(const Telemetry& message, std::uint8_t* out) {
  put_u32(out + 0, message.time_ms);
  put_i32(out + 4, message.left_ticks);
  put_i32(out + 8, message.right_ticks);
  put_f32(out + 12, message.x);
  put_f32(out + 16, message.y);
  put_f32(out + 20, message.theta);
  put_f32(out + 24, message.left_speed);
  put_f32(out + 28, message.right_speed);
  put_u16(out + 32, message.battery_mv);
  put_u16(out + 34, message.status);
  put_u16(out + 36, message.rx_errors);
  put_u8(out + 38, message.last_command_seq);
}

void pack(const Acknowledgement& message, std::uint8_t* out) {
  put_u8(out + 0, message.message_id);
  put_u8(out + 1, message.sequence);
  put_u8(out + 2, message.result);
}

bool unpack(const std::uint8_t* in, std::size_t length, Heartbeat& message) {
  if (length != Heartbeat::kPayloadSize) {
    return false;
  }
  message.uptime_ms = get_u32(in + 0);
  message.version = get_u8(in + 4);
  return true;
}

bool unpack(const std::uint8_t* in, std::size_t length, WheelSpeedCommand& message) {
  if (length != WheelSpeedCommand::kPayloadSize) {
    return false;
  }
  message.left = get_f32(in + 0);
  message.right = get_f32(in + 4);
  message.duration_ms = get_u16(in + 8);
  message.flags = get_u8(in + 10);
  return true;
}

bool unpack(const std::uint8_t* in, std::size_t length, StopCommand& message) {
  if (length != StopCommand::kPayloadSize) {
    return false;
  }
  message.reason = get_u8(in + 0);
  return true;
}

bool unpack(const std::uint8_t* in, std::size_t length, ParamSet& message) {
  if (length != ParamSet::kPayloadSize) {
    return false;
  }
  message.max_wheel_speed = get_f32(in + 0);
  message.max_acceleration = get_f32(in + 4);
  message.watchdog_timeout_ms = get_u16(in + 8);
  return true;
}

bool unpack(const std::uint8_t* in, std::size_t length, Telemetry& message) {
  if (length != Telemetry::kPayloadSize) {
    return false;
  }
  message.time_ms = get_u32(in + 0);
  message.left_ticks = get_i32(in + 4);
  message.right_ticks = get_i32(in + 8);
  message.x = get_f32(in + 12);
  message.y = get_f32(in + 16);
  message.theta = get_f32(in + 20);
  message.left_speed = get_f32(in + 24);
  message.right_speed = get_f32(in + 28);
  message.battery_mv = get_u16(in + 32);
  message.status = get_u16(in + 34);
  message.rx_errors = get_u16(in + 36);
  message.last_command_seq = get_u8(in + 38);
  return true;
}

bool unpack(const std::uint8_t* in, std::size_t length, Acknowledgement& message) {
  if (length != Acknowledgement::kPayloadSize) {
    return false;
  }
  message.message_id = get_u8(in + 0);
  message.sequence = get_u8(in + 1);
  message.result = get_u8(in + 2);
  return true;
}

}  // namespace terraclean::firmware
