// renderer/accel/embree_device.cpp — RTCDevice lifetime and the error callback.
#include "renderer/accel/embree_device.h"

namespace md3r {

const char* rtc_error_name(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE: return "none";
        case RTC_ERROR_UNKNOWN: return "unknown";
        case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported cpu";
        case RTC_ERROR_CANCELLED: return "cancelled";
    }
    return "?";
}

EmbreeDevice::EmbreeDevice() {
    dev_ = rtcNewDevice(nullptr);
    if (!dev_) {
        create_error_ = std::string("rtcNewDevice failed: ") + rtc_error_name(rtcGetDeviceError(nullptr));
        return;
    }
    rtcSetDeviceErrorFunction(dev_, &EmbreeDevice::on_error, this);
}

EmbreeDevice::~EmbreeDevice() {
    if (dev_) rtcReleaseDevice(dev_);
}

void EmbreeDevice::on_error(void* self, RTCError code, const char* msg) {
    auto* d = static_cast<EmbreeDevice*>(self);
    std::lock_guard<std::mutex> lock(d->mu_);
    d->last_ = std::string(rtc_error_name(code)) + ": " + (msg ? msg : "");
}

std::string EmbreeDevice::last_error() const {
    std::lock_guard<std::mutex> lock(mu_);
    return last_;
}

void EmbreeDevice::clear_error() {
    std::lock_guard<std::mutex> lock(mu_);
    last_.clear();
}

}  // namespace md3r
