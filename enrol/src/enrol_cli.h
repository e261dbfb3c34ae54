// enrol's ROS-free path: `enrol --recording FILE --model BASE --name NAME [...]` adapts the
// base model to the signer of a recording (eval/enrolment_files.h) without a ROS master.
#pragma once

namespace sign_hand {

// True when the command line asks for the offline path (--recording, or --help).
bool wantsOfflineEnrol(int argc, char** argv);
// Exit status: 0 written, 1 bad usage, 2 unreadable input or unusable data.
int runOfflineEnrol(int argc, char** argv);

}  // namespace sign_hand
