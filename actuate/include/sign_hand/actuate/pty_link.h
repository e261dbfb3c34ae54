// The stable device path of an emulated board: a symlink (e.g. /tmp/sign_hand_hand) to the
// pty slave the emulator made, so a motor node can be configured with a fixed `~port` while
// each emulator run gets a fresh /dev/pts/N. Shared by the servo emulator and the
// firmware-in-the-loop bridge.
#pragma once

#include <string>

namespace sign_hand::actuate {

// Points `link` at `target` atomically (symlink beside it, then rename over it), so a client
// never sees a half-made link, and an old link from a crashed run is simply replaced.
// On failure returns false with `error` naming the link, the target and the errno text.
bool replaceSymlink(const std::string& target, const std::string& link, std::string& error);

// Removes `link` only if it still points at `target`: another emulator may own it by now.
void removeSymlinkTo(const std::string& link, const std::string& target);

}  // namespace sign_hand::actuate
