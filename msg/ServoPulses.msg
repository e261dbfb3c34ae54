# Servo pulses measured on the pins of a firmware-in-the-loop board (firmware_board: the real
# firmware image on simavr), published once per 20 ms servo frame of simulated time.
Header header            # stamp: wall time of publishing
float64 sim_time         # s, the emulated microcontroller's clock (cycle counter / 16 MHz)
float32[] width_us       # per channel (fingers thumb..pinky, or the wrist), the latest pulse, us
uint64[] width_cycles    # the same in CPU cycles at 16 MHz (one 0.5 us timer tick = 8 cycles)
bool[] driven            # the channel pulsed during the last servo frame (false: torque off)
