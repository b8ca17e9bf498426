// renderer/accel/accel.cpp — Accel::create: the factory of the Embree implementation.
#include "renderer/accel/accel.h"

#include "renderer/accel/embree_accel.h"

namespace md3r {

Expected<std::unique_ptr<Accel>> Accel::create(BvhPolicy policy) {
    auto a = std::make_unique<EmbreeAccel>(policy);
    if (auto r = a->init(); !r) return fail(std::move(r.error()));
    return std::unique_ptr<Accel>(std::move(a));
}

}  // namespace md3r
