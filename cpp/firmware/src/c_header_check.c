/* Compiled as C99 (not linked): proves tc_robot.h is valid C and that a C
 * sketch can call every function. */
#include "terraclean/firmware/tc_robot.h"

void tc_robot_c_header_check(void);

void tc_robot_c_header_check(void) {
  static tc_robot robot;
  tc_robot_config config;
  tc_robot_sensors sensors = {0, 0, 7400};
  tc_wheel_speeds speeds;
  tc_pose pose;
  tc_link_counters counters;
  uint8_t key[TC_SIGNING_KEY_SIZE] = {0};
  uint8_t frame[TC_MAX_FRAME_SIZE];
  uint8_t byte = 0;
  tc_robot_default_config(&config);
  if (tc_robot_init(&robot, &config) != TC_OK) {
    return;
  }
  (void)tc_robot_set_signing_key(&robot, key, 0);
  tc_robot_receive_byte(&robot, 0xD5);
  tc_robot_tick(&robot, 10, &sensors, &speeds);
  while (tc_robot_next_tx_byte(&robot, &byte)) {
  }
  (void)tc_robot_next_tx_frame(&robot, frame, sizeof frame);
  tc_robot_pose(&robot, &pose);
  (void)tc_robot_status(&robot);
  tc_robot_counters(&robot, &counters);
}
