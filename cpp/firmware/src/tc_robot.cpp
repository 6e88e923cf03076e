// The C API over RobotCore: a RobotCore lives in the tc_robot's storage,
// constructed there by placement new.

#include "terraclean/firmware/tc_robot.h"

#include <new>

#include "terraclean/firmware/robot_core.hpp"

namespace {

using terraclean::firmware::RobotConfig;
using terraclean::firmware::RobotCore;

static_assert(sizeof(RobotCore) <= TC_ROBOT_STORAGE_SIZE, "TC_ROBOT_STORAGE_SIZE is too small");
static_assert(alignof(RobotCore) <= alignof(tc_robot), "tc_robot is not aligned enough");
static_assert(TC_MAX_FRAME_SIZE == terraclean::firmware::kMaxFrameSize, "TC_MAX_FRAME_SIZE is stale");
static_assert(TC_SIGNING_KEY_SIZE == terraclean::firmware::kSigningKeySize, "TC_SIGNING_KEY_SIZE is stale");

RobotCore& core(tc_robot* robot) { return *std::launder(reinterpret_cast<RobotCore*>(robot->storage.bytes)); }
const RobotCore& core(const tc_robot* robot) {
  return *std::launder(reinterpret_cast<const RobotCore*>(robot->storage.bytes));
}

RobotConfig to_config(const tc_robot_config& c) {
  RobotConfig config;
  config.ticks_per_metre = c.ticks_per_metre;
  config.wheel_base = c.wheel_base;
  config.max_wheel_speed = c.max_wheel_speed;
  config.max_acceleration = c.max_acceleration;
  config.watchdog_timeout_ms = c.watchdog_timeout_ms;
  config.telemetry_period_ms = c.telemetry_period_ms;
  config.system_id = c.system_id;
  return config;
}

}  // namespace

extern "C" {

void tc_robot_default_config(tc_robot_config* config) {
  if (config == nullptr) {
    return;
  }
  const RobotConfig defaults;
  config->ticks_per_metre = defaults.ticks_per_metre;
  config->wheel_base = defaults.wheel_base;
  config->max_wheel_speed = defaults.max_wheel_speed;
  config->max_acceleration = defaults.max_acceleration;
  config->watchdog_timeout_ms = defaults.watchdog_timeout_ms;
  config->telemetry_period_ms = defaults.telemetry_period_ms;
  config->system_id = defaults.system_id;
}

int tc_robot_init(tc_robot* robot, const tc_robot_config* config) {
  if (robot == nullptr) {
    return TC_ERROR_NULL;
  }
  const RobotConfig chosen = config == nullptr ? RobotConfig{} : to_config(*config);
  if (!terraclean::firmware::is_valid(chosen)) {
    return TC_ERROR_CONFIG;
  }
  // RobotCore is trivially destructible in effect (no resources), so a
  // second init simply builds a fresh one over the old.
  new (robot->storage.bytes) RobotCore(chosen);
  return TC_OK;
}

int tc_robot_set_signing_key(tc_robot* robot, const uint8_t* key, uint8_t link_id) {
  if (robot == nullptr || key == nullptr) {
    return TC_ERROR_NULL;
  }
  terraclean::firmware::SigningKey signing_key;
  for (std::size_t i = 0; i < terraclean::firmware::kSigningKeySize; ++i) {
    signing_key.bytes[i] = key[i];
  }
  core(robot).enable_signing(signing_key, link_id);
  return TC_OK;
}

void tc_robot_receive_byte(tc_robot* robot, uint8_t byte) { core(robot).receive_byte(byte); }

void tc_robot_tick(tc_robot* robot, uint32_t now_ms, const tc_robot_sensors* sensors, tc_wheel_speeds* out) {
  terraclean::firmware::RobotSensors readings;
  if (sensors != nullptr) {
    readings.left_ticks = sensors->left_ticks;
    readings.right_ticks = sensors->right_ticks;
    readings.battery_mv = sensors->battery_mv;
  }
  const terraclean::firmware::WheelSpeeds speeds = core(robot).tick(now_ms, readings);
  if (out != nullptr) {
    out->left = speeds.left;
    out->right = speeds.right;
  }
}

int tc_robot_next_tx_byte(tc_robot* robot, uint8_t* byte) {
  if (byte == nullptr) {
    return 0;
  }
  return core(robot).next_tx_byte(*byte) ? 1 : 0;
}

size_t tc_robot_next_tx_frame(tc_robot* robot, uint8_t* out, size_t capacity) {
  if (out == nullptr) {
    return 0;
  }
  return core(robot).next_tx_frame(out, capacity);
}

void tc_robot_pose(const tc_robot* robot, tc_pose* out) {
  const terraclean::firmware::OdometryPose& pose = core(robot).pose();
  out->x = pose.x;
  out->y = pose.y;
  out->theta = pose.theta;
}

uint16_t tc_robot_status(const tc_robot* robot) { return core(robot).status(); }

void tc_robot_counters(const tc_robot* robot, tc_link_counters* out) {
  const terraclean::firmware::LinkCounters& c = core(robot).counters();
  out->frames_ok = c.frames_ok;
  out->bad_crc = c.bad_crc;
  out->bad_length = c.bad_length;
  out->bad_flags = c.bad_flags;
  out->unknown_message = c.unknown_message;
  out->bad_signature = c.bad_signature;
  out->replayed = c.replayed;
  out->unsigned_refused = c.unsigned_refused;
  out->sequence_lost = c.sequence_lost;
  out->garbage_bytes = c.garbage_bytes;
}

}  // extern "C"
