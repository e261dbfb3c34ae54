#include "sign_hand/record/record_event.h"

namespace sign_hand::core {

const char* recordEventKindName(RecordEventKind kind) {
  switch (kind) {
    case RecordEventKind::kInfo:
      return "info";
    case RecordEventKind::kPrompt:
      return "prompt";
    case RecordEventKind::kStarted:
      return "started";
    case RecordEventKind::kProgress:
      return "progress";
    case RecordEventKind::kRefused:
      return "refused";
    case RecordEventKind::kCancelled:
      return "cancelled";
    case RecordEventKind::kAccepted:
      return "accepted";
    case RecordEventKind::kFinished:
      return "finished";
  }
  return "unknown";
}

}  // namespace sign_hand::core
