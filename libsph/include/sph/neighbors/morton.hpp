#pragma once
/// Morton (Z-order) keys of integer cell coordinates: interleaved bits, so cells close in space
/// are close in memory once particles are sorted by key.
#include <array>
#include <cstdint>

namespace sph {

inline std::uint64_t spread_bits_2(std::uint32_t v) noexcept {  // 32 bits -> even bits of 64
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}
inline std::uint64_t spread_bits_3(std::uint32_t v) noexcept {  // 21 bits -> every third bit
  std::uint64_t x = v & 0x1FFFFF;
  x = (x | (x << 32)) & 0x1F00000000FFFFull;
  x = (x | (x << 16)) & 0x1F0000FF0000FFull;
  x = (x | (x << 8)) & 0x100F00F00F00F00Full;
  x = (x | (x << 4)) & 0x10C30C30C30C30C3ull;
  x = (x | (x << 2)) & 0x1249249249249249ull;
  return x;
}

template <int D>
std::uint64_t morton_key(const std::array<int, D>& c) noexcept {
  if constexpr (D == 1)
    return static_cast<std::uint64_t>(c[0]);
  else if constexpr (D == 2)
    return spread_bits_2(static_cast<std::uint32_t>(c[0])) |
           (spread_bits_2(static_cast<std::uint32_t>(c[1])) << 1);
  else
    return spread_bits_3(static_cast<std::uint32_t>(c[0])) |
           (spread_bits_3(static_cast<std::uint32_t>(c[1])) << 1) |
           (spread_bits_3(static_cast<std::uint32_t>(c[2])) << 2);
}

}  // namespace sph
