#pragma once
// Limits on what a scene may ask for, so that a small file (or a scene embedded in a shared PNG) cannot take
// the machine's memory or time: each is checked before anything is allocated for it and refused with a
// ParseError naming the key and the limit (docs: the scene-format reference, "Limits").
#include <cstddef>
#include <cstdint>

namespace scene {

inline constexpr std::size_t kMaxSceneBytes = std::size_t(1) << 20;    // a scene's JSON text: 1 MiB
inline constexpr int kMaxJsonDepth = 32;                                // nesting of arrays and objects
inline constexpr std::size_t kMaxGhosts = 256;                          // ghosts/orientations + ghosts/t
inline constexpr std::size_t kMaxTrailPoints = 64;                      // trails/points
inline constexpr std::size_t kMaxTrailSamples = 1000000;                // trails: points × samples
inline constexpr long long kMaxPixels = 4096LL * 4096;                  // width × height
inline constexpr long long kMaxSamples = 4096LL * 4096 * 4;             // width × height × max(1, msaa)

}  // namespace scene
