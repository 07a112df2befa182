// Shared port helpers: status names, acceptance filter, error-frame decoding.
#include "fsw/can/can_port.hpp"

namespace syncarm::can {

const char* toString(Status s) noexcept {
  switch (s) {
    case Status::kOk:
      return "kOk";
    case Status::kTimeout:
      return "kTimeout";
    case Status::kBadArgument:
      return "kBadArgument";
    case Status::kWrongState:
      return "kWrongState";
    case Status::kOsError:
      return "kOsError";
    case Status::kErrorFrame:
      return "kErrorFrame";
    case Status::kBusOff:
      return "kBusOff";
    case Status::kMalformed:
      return "kMalformed";
    case Status::kFull:
      return "kFull";
    case Status::kUnsupported:
      return "kUnsupported";
  }
  return "unknown";
}

bool passes(const CanFrame& f, std::span<const CanFilter> filters) noexcept {
  if (filters.empty() || f.isError()) {
    return true;
  }
  for (const CanFilter& flt : filters) {
    // CAN_RAW_FILTER compares the flag bits too (EFF/RTR) when the mask has them.
    if ((f.id & flt.mask) == (flt.id & flt.mask)) {
      return true;
    }
  }
  return false;
}

Status applyErrorFrame(const CanFrame& f, BusState& state) noexcept {
  if ((f.id & kErrBusOff) != 0) {
    state = BusState::kBusOff;
    return Status::kBusOff;
  }
  if ((f.id & kErrRestarted) != 0) {
    state = BusState::kErrorActive;
  } else if ((f.id & kErrCrtl) != 0) {
    const std::uint8_t c = f.data[1];
    if ((c & (kCrtlRxPassive | kCrtlTxPassive)) != 0) {
      state = BusState::kErrorPassive;
    } else if ((c & kCrtlActive) != 0) {
      state = BusState::kErrorActive;
    }
  }
  return Status::kErrorFrame;
}

}  // namespace syncarm::can
