// renderer/accel/embree_device.h — owns one RTCDevice and records the last error its callback saw.
#pragma once

#include <embree3/rtcore.h>

#include <mutex>
#include <string>

namespace md3r {

class EmbreeDevice {
public:
    EmbreeDevice();   // default config: no "threads=" (it would cap TBB process-wide)
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return dev_; }
    bool ok() const { return dev_ != nullptr; }
    const std::string& create_error() const { return create_error_; }

    // Last error reported by Embree since clear_error() ("" = none). Thread-safe.
    std::string last_error() const;
    void clear_error();

private:
    static void on_error(void* self, RTCError code, const char* msg);
    RTCDevice dev_ = nullptr;
    std::string create_error_;
    mutable std::mutex mu_;
    std::string last_;
};

const char* rtc_error_name(RTCError code);

}  // namespace md3r
