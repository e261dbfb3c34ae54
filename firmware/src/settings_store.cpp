#include "settings_store.h"

#include <avr/eeprom.h>

namespace fw {
namespace {

using sign_hand::actuate::BoardSettings;

constexpr uint16_t kMagic = 0x5348;  // "SH"
constexpr uint8_t kVersion = 1;

struct Stored {
  uint16_t magic;
  uint8_t version;
  BoardSettings settings;
  uint16_t crc;  // over version and settings
};

// Raw bytes, not a Stored: BoardSettings has default member initialisers, and an EEMEM object
// with a constructor would be "initialised" at startup by stores to its EEPROM address taken as
// a RAM address, i.e. into the register file.
uint8_t g_stored[sizeof(Stored)] EEMEM;

uint16_t crcOf(const Stored& s) {
  return sign_hand::actuate::crc16Ccitt(&s.version, sizeof(s.version) + sizeof(s.settings));
}

}  // namespace

BoardSettings loadSettings() {
  Stored s;
  eeprom_read_block(&s, &g_stored, sizeof(s));
  for (uint8_t c = 0; c < sign_hand::actuate::kMaxChannels; ++c)
    if (!sign_hand::actuate::validCalibration(s.settings.channels[c])) return BoardSettings();
  if (s.magic != kMagic || s.version != kVersion || s.crc != crcOf(s)) return BoardSettings();
  return s.settings;
}

void saveSettings(const BoardSettings& settings) {
  Stored s;
  s.magic = kMagic;
  s.version = kVersion;
  s.settings = settings;
  s.crc = crcOf(s);
  eeprom_update_block(&s, &g_stored, sizeof(s));
}

}  // namespace fw
