#pragma once
// FNV-1a 64-bit hash, used to fingerprint simulation state in determinism
// tests and to print a run's digest. Not cryptographic.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

namespace swarmpaint {

class Fnv1a {
public:
    void bytes(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) {
            m_state ^= p[i];
            m_state *= 0x100000001b3ull;
        }
    }
    template <typename T>
        requires std::is_trivially_copyable_v<T>
    void value(const T& v) {
        bytes(&v, sizeof(T));
    }
    std::uint64_t digest() const { return m_state; }

private:
    std::uint64_t m_state = 0xcbf29ce484222325ull;
};

}  // namespace swarmpaint
