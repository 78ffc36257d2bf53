// A checksum of float positions by which a coder recognises the frame it coded last without
// keeping a copy of it: Fletcher's two running sums, modulo 2^64, over the floats' bit patterns in
// four interleaved lanes (float k in lane k mod 4), so that the sums of different lanes do not
// wait for each other. The lanes are combined with odd weights on the first sums and even ones on
// the second, so that a change of any one float always changes the checksum (by the difference of
// its bits times an odd number), and so does an exchange of two floats of a lane (the second sum
// weighs each float by its distance from the lane's end; frames below 2^31 floats). Several
// changes could cancel, which a caller handing back the wrong buffer by mistake does not arrange.
// It costs about two instructions a float, where a CRC costs several table lookups, and it runs
// twice every predicted frame. On a big-endian host the two floats of a word trade lanes, which
// changes the checksum but none of the above.
#ifndef AffineOctreePositionChecksum_h
#define AffineOctreePositionChecksum_h

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace aoc
{

/// The checksum of `count` floats.
inline std::uint64_t PositionChecksum(const float* values, std::size_t count)
{
  constexpr std::size_t Lanes = 4;
  std::uint64_t plain[Lanes] = {}, running[Lanes] = {};
  // The whole lanes two floats a 64-bit word (the first in its low half, as little-endian loads
  // them), summed next to the word's high half alone: the first float's sums are the word's
  // less the second's shifted up, modulo 2^64, so the floats need no widening into lanes of
  // their own, and the sums are the lanes' exactly.
  using WordPair = std::uint64_t __attribute__((vector_size(16)));
  WordPair words = {}, seconds = {}, wordsRunning = {}, secondsRunning = {};
  const auto addLanes = [&](std::size_t first)
  {
    WordPair pair;
    std::memcpy(&pair, values + first, sizeof pair);
    words += pair;
    seconds += pair >> 32;
    wordsRunning += words;
    secondsRunning += seconds;
  };
  std::size_t k = 0;
  for (; k + 2 * Lanes <= count; k += 2 * Lanes)
  {
    addLanes(k);
    addLanes(k + Lanes);
  }
  if (k + Lanes <= count)
  {
    addLanes(k);
    k += Lanes;
  }
  for (std::size_t word = 0; word < 2; ++word)
  {
    plain[2 * word] = words[word] - (seconds[word] << 32);
    plain[2 * word + 1] = seconds[word];
    running[2 * word] = wordsRunning[word] - (secondsRunning[word] << 32);
    running[2 * word + 1] = secondsRunning[word];
  }
  for (std::size_t lane = 0; k < count; ++k, ++lane)
  {
    std::uint32_t bits;
    std::memcpy(&bits, values + k, sizeof bits);
    plain[lane] += bits;
    running[lane] += plain[lane];
  }
  std::uint64_t checksum = 0;
  for (std::size_t lane = 0; lane < Lanes; ++lane)
  {
    checksum += (2 * lane + 1) * plain[lane] + (2 * lane + 2) * running[lane];
  }
  return checksum;
}

} // namespace aoc

#endif
