// Calibration and link timeout in EEPROM, with a magic number and a CRC, so a blank or
// half-written EEPROM falls back to the defaults instead of driving a servo to a wrong end.
#pragma once

#include "sign_hand/actuate/board_protocol.h"

namespace fw {

// The stored settings, or the defaults when none are valid.
sign_hand::actuate::BoardSettings loadSettings();
// Writes only the bytes that changed (eeprom_update_block): a new calibration for one channel
// costs at most its 7 bytes, 3.4 ms each.
void saveSettings(const sign_hand::actuate::BoardSettings& settings);

}  // namespace fw
