# A command that reached the servo microcontroller's serial port.
# Published by hand_motor_node / wrist_motor_node on ~commands_written after each write, and by
# the servo emulator on ~received for every frame it decoded.
Header header             # stamp: when the frame finished writing (or was received)
time source_stamp         # Prediction.header.stamp that caused it (zero for none)
int64 source_frame_id     # Prediction.source_frame_id (-1 for none)
string label              # label the targets came from ("" for manual)
uint8 sequence            # protocol sequence number of the frame
bool acknowledged         # the board acknowledged the frame (always true on ~received)
bool enabled              # motors enabled at the time of the write
float32[] targets         # what was written, after clamping: 5 fingers or 1 wrist, [0,1]
