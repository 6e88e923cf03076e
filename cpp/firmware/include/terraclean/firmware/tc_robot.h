/* The robot side of the terraclean link as a plain C API, for an Arduino or
 * ESP32 sketch (see docs/protocol.md, section "C API", for a sketch).
 *
 * A tc_robot is an opaque block of fixed storage: declare one (globally, it
 * is about 1.5 KiB), call tc_robot_init once, then in the control loop feed
 * every received byte to tc_robot_receive_byte, call tc_robot_tick with the
 * time and the encoder counts, drive the motors with the speeds it returns,
 * and send the bytes tc_robot_next_tx_byte hands out. No heap, no
 * exceptions; call everything from one context (not from an interrupt).
 *
 * Units: time [ms], speeds [m/s], accelerations [m/s^2], lengths [m],
 * angles [rad], battery [mV]. */
#ifndef TERRACLEAN_FIRMWARE_TC_ROBOT_H
#define TERRACLEAN_FIRMWARE_TC_ROBOT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Bytes of storage in a tc_robot. */
#define TC_ROBOT_STORAGE_SIZE 1536

/** Size of a signing key [bytes]. */
#define TC_SIGNING_KEY_SIZE 32

/** Largest frame the robot sends or accepts [bytes]. */
#define TC_MAX_FRAME_SIZE 86

/** Opaque robot state; never touch its bytes. */
typedef struct tc_robot {
  union {
    unsigned char bytes[TC_ROBOT_STORAGE_SIZE];
    uint64_t align_u64;
    double align_double;
    void* align_pointer;
  } storage;
} tc_robot;

/** Robot configuration (see RobotConfig in robot_config.hpp). */
typedef struct tc_robot_config {
  float ticks_per_metre;        /**< encoder counts per metre of travel, > 0 */
  float wheel_base;             /**< [m], > 0 */
  float max_wheel_speed;        /**< [m/s], > 0; ceiling for PARAM_SET */
  float max_acceleration;       /**< [m/s^2], > 0; ceiling for PARAM_SET */
  uint16_t watchdog_timeout_ms; /**< [ms], 20..2000, default 200 */
  uint16_t telemetry_period_ms; /**< [ms], 0 = no telemetry, default 50 */
  uint8_t system_id;            /**< robot's system id, default 1 */
} tc_robot_config;

/** Sensor readings at one tick. */
typedef struct tc_robot_sensors {
  int32_t left_ticks;  /**< free-running encoder count, may wrap */
  int32_t right_ticks;
  uint16_t battery_mv; /**< [mV] */
} tc_robot_sensors;

/** Wheel speeds to drive [m/s], positive forwards. */
typedef struct tc_wheel_speeds {
  float left;
  float right;
} tc_wheel_speeds;

/** Odometry pose since start: x, y [m], theta [rad] in [-pi, pi). */
typedef struct tc_pose {
  float x;
  float y;
  float theta;
} tc_pose;

/** Receive counters of the link (see LinkCounters). */
typedef struct tc_link_counters {
  uint32_t frames_ok;
  uint32_t bad_crc;
  uint32_t bad_length;
  uint32_t bad_flags;
  uint32_t unknown_message;
  uint32_t bad_signature;
  uint32_t replayed;
  uint32_t unsigned_refused;
  uint32_t sequence_lost;
  uint32_t garbage_bytes;
} tc_link_counters;

/** Result codes. */
#define TC_OK 0
#define TC_ERROR_NULL (-1)
#define TC_ERROR_CONFIG (-2)

/** Fills `config` with the defaults. */
void tc_robot_default_config(tc_robot_config* config);

/** Sets up `robot` with `config` (NULL: defaults). Returns TC_OK, or
 *  TC_ERROR_CONFIG when a field is out of range (robot left unusable). */
int tc_robot_init(tc_robot* robot, const tc_robot_config* config);

/** Requires signed frames and signs every frame sent, with the 32-byte
 *  shared `key` and this link's id `link_id`. Returns TC_OK. */
int tc_robot_set_signing_key(tc_robot* robot, const uint8_t* key, uint8_t link_id);

/** Feeds one byte received from the link. */
void tc_robot_receive_byte(tc_robot* robot, uint8_t byte);

/** One control step at time `now_ms` [ms]; writes the wheel speeds to
 *  drive to `out`. Call at a steady rate (e.g. every 10 ms). */
void tc_robot_tick(tc_robot* robot, uint32_t now_ms, const tc_robot_sensors* sensors, tc_wheel_speeds* out);

/** Takes the next byte to send into `byte`; returns 1, or 0 when none. */
int tc_robot_next_tx_byte(tc_robot* robot, uint8_t* byte);

/** Takes the next whole frame into `out`; returns its size [bytes], or 0
 *  when none is queued or it does not fit in `capacity`. */
size_t tc_robot_next_tx_frame(tc_robot* robot, uint8_t* out, size_t capacity);

/** The odometry pose. */
void tc_robot_pose(const tc_robot* robot, tc_pose* out);

/** Telemetry status bits (see messages.hpp, namespace status). */
uint16_t tc_robot_status(const tc_robot* robot);

/** The receive counters. */
void tc_robot_counters(const tc_robot* robot, tc_link_counters* out);

#ifdef __cplusplus
}
#endif

#endif /* TERRACLEAN_FIRMWARE_TC_ROBOT_H */
