// Which board this image is, and where its servos are wired. One source tree, two builds:
// `make hand` defines SIGN_HAND_BOARD_HAND, `make wrist` SIGN_HAND_BOARD_WRIST (firmware/Makefile).
#pragma once

#include <stdint.h>

#include "sign_hand/actuate/board_protocol.h"

namespace fw {

#if defined(SIGN_HAND_BOARD_HAND)
constexpr sign_hand::actuate::JointGroup kGroup = sign_hand::actuate::JointGroup::kHand;
#elif defined(SIGN_HAND_BOARD_WRIST)
constexpr sign_hand::actuate::JointGroup kGroup = sign_hand::actuate::JointGroup::kWrist;
#else
#error "define SIGN_HAND_BOARD_HAND or SIGN_HAND_BOARD_WRIST"
#endif

constexpr uint8_t kChannels = kGroup == sign_hand::actuate::JointGroup::kHand ? 5 : 1;

// Servo signal pins: channel c on PORTB bit c (Arduino Uno/Nano D8 + c): thumb D8, index D9,
// middle D10, ring D11, pinky D12; the wrist board's one servo on D8. One port, so an edge is a
// single `out` instruction.
constexpr uint8_t kServoMask = static_cast<uint8_t>((1u << kChannels) - 1);

// Timer1 runs at F_CPU / 8: 2 ticks per microsecond at 16 MHz, the servo pulse resolution.
constexpr uint8_t kTicksPerUs = static_cast<uint8_t>(F_CPU / 8000000UL);

constexpr uint32_t kBaudRate = 115200;

}  // namespace fw
