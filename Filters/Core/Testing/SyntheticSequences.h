// Deterministic test sequences for the codec tests: a deforming tessellated sphere, and a sheet
// that rests, is struck, rings down and rests again.
#ifndef AocSyntheticSequences_h
#define AocSyntheticSequences_h

#include "AffineOctreeCodec.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace aoctest
{

/// A UV sphere of rings x segments vertices, triangulated, as the codec's topology.
struct SphereMesh
{
  SphereMesh(int rings, int segments)
  {
    for (int r = 0; r < rings; ++r)
    {
      const double theta = M_PI * (r + 0.5) / rings;
      for (int s = 0; s < segments; ++s)
      {
        const double phi = 2.0 * M_PI * s / segments;
        this->Rest.push_back(std::sin(theta) * std::cos(phi));
        this->Rest.push_back(std::sin(theta) * std::sin(phi));
        this->Rest.push_back(std::cos(theta));
      }
    }
    this->Mesh.NumberOfPoints = static_cast<std::uint64_t>(rings) * segments;
    for (int r = 0; r + 1 < rings; ++r)
    {
      for (int s = 0; s < segments; ++s)
      {
        const std::int64_t a = r * segments + s, b = r * segments + (s + 1) % segments;
        const std::int64_t c = a + segments, d = b + segments;
        for (std::int64_t id : { a, b, c, b, d, c })
        {
          this->Mesh.Polys.Connectivity.push_back(id);
          if (this->Mesh.Polys.Connectivity.size() % 3 == 0)
          {
            this->Mesh.Polys.Offsets.push_back(
              static_cast<std::int64_t>(this->Mesh.Polys.Connectivity.size()));
          }
        }
      }
    }
  }

  /// Frame `f`: the sphere bent, twisted and rippled by amounts that grow smoothly with f,
  /// scaled by `scale` and offset so it drifts through space.
  std::vector<float> Frame(int f, double scale = 10.0) const
  {
    std::vector<float> positions(this->Rest.size());
    const double t = 0.05 * f;
    for (std::size_t i = 0; i < this->Rest.size() / 3; ++i)
    {
      const double x = this->Rest[3 * i], y = this->Rest[3 * i + 1], z = this->Rest[3 * i + 2];
      const double twist = 0.6 * std::sin(t) * z;
      const double ripple = 1.0 + 0.1 * std::sin(4.0 * z + 3.0 * t);
      const double bend = 0.3 * std::sin(0.7 * t) * z * z;
      positions[3 * i] = static_cast<float>(
        scale * (ripple * (x * std::cos(twist) - y * std::sin(twist)) + bend + t));
      positions[3 * i + 1] =
        static_cast<float>(scale * ripple * (x * std::sin(twist) + y * std::cos(twist)));
      positions[3 * i + 2] = static_cast<float>(scale * (1.0 + 0.2 * std::sin(t)) * z);
    }
    return positions;
  }

  std::vector<double> Rest;
  aoc::Topology Mesh;
};

/// A square sheet of side x side vertices in the xy plane, [-scale, scale]^2, triangulated, that
/// holds still, is struck at its centre, rings down and holds still again: frames
/// [0, RestFrames) are the flat sheet, the next RingingFrames carry a dent and a ripple that
/// spreads from the centre and decays (vertices the ripple has not reached stay exactly flat),
/// every fourth of them repeating the one before (a restart dump), and the last RestFrames repeat
/// the last ringing frame. A repeated frame is bit for bit the frame before it.
struct StruckSheet
{
  static constexpr int RestFrames = 6;
  static constexpr int RingingFrames = 14;

  explicit StruckSheet(int side, double scale = 10.0)
    : Side(side)
    , Scale(scale)
  {
    this->Mesh.NumberOfPoints = static_cast<std::uint64_t>(side) * side;
    for (int row = 0; row + 1 < side; ++row)
    {
      for (int column = 0; column + 1 < side; ++column)
      {
        const std::int64_t a = row * side + column, b = a + 1, c = a + side, d = c + 1;
        for (std::int64_t id : { a, b, d, a, d, c })
        {
          this->Mesh.Polys.Connectivity.push_back(id);
          if (this->Mesh.Polys.Connectivity.size() % 3 == 0)
          {
            this->Mesh.Polys.Offsets.push_back(
              static_cast<std::int64_t>(this->Mesh.Polys.Connectivity.size()));
          }
        }
      }
    }
  }

  static int NumberOfFrames() { return 2 * RestFrames + RingingFrames; }

  /// The simulated time of frame f, in frames since the strike: 0 before it, one step a ringing
  /// frame but for the repeats, frozen once the sheet rests again.
  static int TimeOf(int f)
  {
    if (f < RestFrames)
    {
      return 0;
    }
    const int ringing = std::min(f - RestFrames, RingingFrames - 1) + 1;
    return ringing - ringing / 4;
  }

  /// Whether frame f is bit for bit frame f - 1.
  static bool RepeatsPrevious(int f) { return f > 0 && TimeOf(f) == TimeOf(f - 1); }

  std::vector<float> Frame(int f) const
  {
    const double t = TimeOf(f);
    const double front = 0.12 * t;
    std::vector<float> positions;
    for (int row = 0; row < this->Side; ++row)
    {
      for (int column = 0; column < this->Side; ++column)
      {
        const double x = 2.0 * column / (this->Side - 1) - 1.0;
        const double y = 2.0 * row / (this->Side - 1) - 1.0;
        const double r = std::sqrt(x * x + y * y);
        double z = 0.0;
        if (r < front)
        {
          const double dent = r < 0.4 ? -0.05 * (1.0 - r * r / 0.16) * (1.0 - r * r / 0.16) : 0.0;
          const double ripple = 0.08 * std::exp(-t / 4.0) * std::sin(9.0 * (front - r));
          z = dent * (1.0 - std::exp(-t / 2.0)) + ripple;
        }
        positions.push_back(static_cast<float>(this->Scale * x));
        positions.push_back(static_cast<float>(this->Scale * y));
        positions.push_back(static_cast<float>(this->Scale * z));
      }
    }
    return positions;
  }

  int Side;
  double Scale;
  aoc::Topology Mesh;
};

/// The edge of the root cube of a frame: its bounding box's longest side.
inline double RootCubeEdgeOf(const std::vector<float>& positions)
{
  double lo[3] = { INFINITY, INFINITY, INFINITY }, hi[3] = { -INFINITY, -INFINITY, -INFINITY };
  for (std::size_t i = 0; i < positions.size(); ++i)
  {
    lo[i % 3] = std::min(lo[i % 3], static_cast<double>(positions[i]));
    hi[i % 3] = std::max(hi[i % 3], static_cast<double>(positions[i]));
  }
  return std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.0 });
}

/// The largest vertex distance between two frames, in world units.
inline double MaximumDistance(const std::vector<float>& a, const float* b)
{
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size() / 3; ++i)
  {
    double squared = 0.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double d = static_cast<double>(a[3 * i + axis]) - b[3 * i + axis];
      squared += d * d;
    }
    worst = std::max(worst, std::sqrt(squared));
  }
  return worst;
}

} // namespace aoctest

#endif
