// loaders/base/expected.h — Expected<T>: a value or an md3r::Error (C++20 has no std::expected).
// Loaders return these; nothing throws across module boundaries.
#pragma once

#include <cassert>
#include <utility>
#include <variant>

#include "loaders/base/error.h"

namespace md3r {

struct Unexpected {
    Error error;
};
inline Unexpected fail(Error e) { return Unexpected{std::move(e)}; }
inline Unexpected fail(SourceLoc where, std::string msg) { return Unexpected{Error(std::move(where), std::move(msg))}; }

template <class T>
class [[nodiscard]] Expected {
public:
    Expected(T value) : v_(std::in_place_index<0>, std::move(value)) {}
    Expected(Unexpected u) : v_(std::in_place_index<1>, std::move(u.error)) {}
    Expected(Error e) : v_(std::in_place_index<1>, std::move(e)) {}

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() & { assert(ok()); return std::get<0>(v_); }
    const T& value() const& { assert(ok()); return std::get<0>(v_); }
    T&& value() && { assert(ok()); return std::get<0>(std::move(v_)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    const Error& error() const { assert(!ok()); return std::get<1>(v_); }
    Error& error() { assert(!ok()); return std::get<1>(v_); }

private:
    std::variant<T, Error> v_;
};

template <>
class [[nodiscard]] Expected<void> {
public:
    Expected() = default;
    Expected(Unexpected u) : err_(std::move(u.error)), ok_(false) {}
    Expected(Error e) : err_(std::move(e)), ok_(false) {}
    bool ok() const { return ok_; }
    explicit operator bool() const { return ok_; }
    const Error& error() const { assert(!ok_); return err_; }
    Error& error() { assert(!ok_); return err_; }

private:
    Error err_;
    bool ok_ = true;
};

// Propagate an error from an Expected expression: MD3R_TRY(auto x, parse(...));
#define MD3R_CONCAT_INNER(a, b) a##b
#define MD3R_CONCAT(a, b) MD3R_CONCAT_INNER(a, b)
#define MD3R_TRY(decl, expr)                                              \
    auto MD3R_CONCAT(_md3r_try_, __LINE__) = (expr);                      \
    if (!MD3R_CONCAT(_md3r_try_, __LINE__).ok())                          \
        return ::md3r::fail(std::move(MD3R_CONCAT(_md3r_try_, __LINE__).error())); \
    decl = std::move(MD3R_CONCAT(_md3r_try_, __LINE__).value())

}  // namespace md3r
