#pragma once

// The message of what a call throws, for tests that assert the exact sentence a user reads.

#include <exception>
#include <functional>
#include <string>

namespace gw::test {

/// What `f` throws, as its what(); "no error" when it throws nothing.
inline std::string errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const std::exception &e) {
        return e.what();
    }
    return "no error";
}

} // namespace gw::test
