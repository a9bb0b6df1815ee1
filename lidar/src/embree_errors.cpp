#include <string>

#include "embree_scene.hpp"
#include "skydome/core/error.hpp"

namespace skydome {

namespace {

const char* ErrorCodeName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "none";
    case RTC_ERROR_UNKNOWN:
      return "unknown";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised code";
}

}  // namespace

void EmbreeErrorSink::Callback(void* user, RTCError code, const char* message) {
  auto* sink = static_cast<EmbreeErrorSink*>(user);
  std::lock_guard lock(sink->mutex_);
  if (sink->failed_) return;  // the first error is the cause; later ones are consequences
  sink->failed_ = true;
  sink->first_message_ = std::string(ErrorCodeName(code)) + ": " + (message ? message : "");
}

void EmbreeErrorSink::ThrowIfError(const char* what) {
  std::lock_guard lock(mutex_);
  if (!failed_) return;
  failed_ = false;
  throw ProcessingError(std::string("Embree error during ") + what + ": " + first_message_);
}

RTCDevice NewEmbreeDevice(EmbreeErrorSink& sink) {
  RTCDevice device = rtcNewDevice(nullptr);
  if (device == nullptr) {
    throw ProcessingError("Embree device creation failed: " +
                          std::string(ErrorCodeName(rtcGetDeviceError(nullptr))));
  }
  rtcSetDeviceErrorFunction(device, &EmbreeErrorSink::Callback, &sink);
  return device;
}

}  // namespace skydome
