// The codec's promise over many random sequences (fixed seed): every decoded vertex of a predicted
// frame is within ME x the edge of the previous decoded frame's root cube, every intra frame within
// ME x its own root cube, and FrameDecoder rebuilds the FrameEncoder's reconstruction bit for bit.
// Random meshes (point clouds, surfaces, planes, lines, clusters, tiny ones), smooth and
// non-smooth motions, repeated frames, ME in [1e-4, 0.2], k in [8, 24], random keyframe intervals,
// every mode.
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

namespace
{

constexpr int NumberOfSequences = 1200;

using Random = std::mt19937_64;

double Uniform(Random& random, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(random);
}

int UniformInt(Random& random, int lo, int hi)
{
  return std::uniform_int_distribution<int>(lo, hi)(random);
}

enum class Shape
{
  Cloud,
  Sphere,
  Plane,
  Line,
  Clusters,
  Count
};

struct RandomSequence
{
  aoc::CodecParameters Parameters;
  aoc::Topology Mesh;
  std::vector<std::vector<float>> Frames;
  std::string Description;
};

std::vector<double> RestShape(Random& random, Shape shape, std::size_t points)
{
  std::vector<double> rest(3 * points);
  double centres[4][3];
  for (auto& centre : centres)
  {
    for (double& c : centre)
    {
      c = Uniform(random, -1, 1);
    }
  }
  for (std::size_t i = 0; i < points; ++i)
  {
    double* p = &rest[3 * i];
    switch (shape)
    {
      case Shape::Sphere:
      {
        const double z = Uniform(random, -1, 1), phi = Uniform(random, 0, 2 * M_PI);
        const double r = std::sqrt(1 - z * z);
        p[0] = r * std::cos(phi);
        p[1] = r * std::sin(phi);
        p[2] = z;
        break;
      }
      case Shape::Plane: // coplanar: the SVD path of the affine fit
        p[0] = Uniform(random, -1, 1);
        p[1] = Uniform(random, -1, 1);
        p[2] = 0.3 * p[0] - 0.2 * p[1];
        break;
      case Shape::Line: // collinear
      {
        const double t = Uniform(random, -1, 1);
        p[0] = t;
        p[1] = 0.5 * t;
        p[2] = -0.25 * t;
        break;
      }
      case Shape::Clusters:
      {
        const double* centre = centres[i % 4];
        for (int axis = 0; axis < 3; ++axis)
        {
          p[axis] = centre[axis] + 0.01 * Uniform(random, -1, 1);
        }
        break;
      }
      default:
        for (int axis = 0; axis < 3; ++axis)
        {
          p[axis] = Uniform(random, -1, 1);
        }
    }
  }
  return rest;
}

RandomSequence MakeSequence(Random& random, int index)
{
  RandomSequence sequence;
  aoc::CodecParameters& parameters = sequence.Parameters;
  parameters.MaximumError = std::pow(10.0, Uniform(random, -4.0, std::log10(0.2)));
  parameters.QuantizationBits = UniformInt(random, 8, 24);
  parameters.KeyframeInterval = UniformInt(random, 0, 3) == 0 ? UniformInt(random, 1, 4) : 0;
  parameters.Mode = static_cast<aoc::CodingMode>(index % aoc::NumberOfCodingModes);

  const auto shape = static_cast<Shape>(UniformInt(random, 0, int(Shape::Count) - 1));
  const int size = UniformInt(random, 0, 9);
  const std::size_t points =
    size == 0 ? UniformInt(random, 1, 6) : UniformInt(random, 7, size < 8 ? 400 : 3000);
  const std::vector<double> rest = RestShape(random, shape, points);
  sequence.Mesh.NumberOfPoints = points;
  const int triangles = UniformInt(random, 0, 2 * static_cast<int>(points));
  for (int t = 0; t < triangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      sequence.Mesh.Polys.Connectivity.push_back(UniformInt(random, 0, int(points) - 1));
    }
    sequence.Mesh.Polys.Offsets.push_back(3 * (t + 1));
  }

  const double scale = std::pow(10.0, Uniform(random, -3, 3));
  const double offset[3] = { scale * Uniform(random, -100, 100),
    scale * Uniform(random, -100, 100),
    scale * Uniform(random, -100, 100) };
  const bool smooth = UniformInt(random, 0, 1) == 0;
  const double speed = Uniform(random, 0.0, 0.2);
  const double wobble = Uniform(random, 0.0, 0.3);
  const int frames = UniformInt(random, 2, 8);
  std::vector<double> current = rest;
  for (int f = 0; f < frames; ++f)
  {
    // Now and then a frame repeats the one before (a still frame, kept only where the previous
    // reconstruction holds it within its own root cube's bound).
    if (f > 0 && UniformInt(random, 0, 4) == 0)
    {
      sequence.Frames.push_back(sequence.Frames.back());
      continue;
    }
    if (smooth)
    {
      // Rotation about z, drift and a travelling wave: smooth in time.
      const double angle = speed * f, c = std::cos(angle), s = std::sin(angle);
      for (std::size_t i = 0; i < points; ++i)
      {
        const double* p = &rest[3 * i];
        const double wave = wobble * std::sin(3 * p[0] + 0.7 * f);
        current[3 * i] = c * p[0] - s * p[1] + 0.1 * speed * f;
        current[3 * i + 1] = s * p[0] + c * p[1] + wave * p[2];
        current[3 * i + 2] = p[2] * (1 + 0.5 * wobble * std::sin(0.3 * f));
      }
    }
    else if (f > 0)
    {
      // Jumps of random subsets, now and then a whole new shape: nothing to predict.
      const bool reshuffle = UniformInt(random, 0, 4) == 0;
      for (std::size_t i = 0; i < 3 * points; ++i)
      {
        if (reshuffle)
        {
          current[i] = Uniform(random, -1, 1);
        }
        else if (UniformInt(random, 0, 3) == 0)
        {
          current[i] += Uniform(random, -0.5, 0.5);
        }
      }
    }
    std::vector<float> positions(3 * points);
    for (std::size_t i = 0; i < 3 * points; ++i)
    {
      positions[i] = static_cast<float>(offset[i % 3] + scale * current[i]);
    }
    sequence.Frames.push_back(positions);
  }
  sequence.Description = "sequence " + std::to_string(index) + " (mode " +
    std::to_string(int(parameters.Mode)) + ", shape " + std::to_string(int(shape)) + ", " +
    std::to_string(points) + " points, " + std::to_string(frames) + " frames, " +
    (smooth ? "smooth" : "non-smooth") + ", ME " + std::to_string(parameters.MaximumError) +
    ", k " + std::to_string(parameters.QuantizationBits) + ", K " +
    std::to_string(parameters.KeyframeInterval) + ")";
  return sequence;
}

} // namespace

int main()
{
  Random random(0x5EED0005);
  double worstRatio = 0.0;
  std::size_t failed = 0, frames = 0;
  for (int index = 0; index < NumberOfSequences && failed < 10; ++index)
  {
    const RandomSequence sequence = MakeSequence(random, index);
    frames += sequence.Frames.size();
    std::string broken;
    try
    {
      broken = aoctest::VerifyRoundTrip(
        sequence.Parameters, sequence.Frames, { sequence.Mesh }, &worstRatio);
    }
    catch (const aoc::CodecError& error)
    {
      broken = std::string("CodecError: ") + error.what();
    }
    failed += AOC_CHECK_MSG(broken.empty(), sequence.Description + ": " + broken) ? 0 : 1;
  }
  std::cout << NumberOfSequences << " sequences, " << frames
            << " frames; largest vertex error / bound: " << worstRatio << "\n";
  return aoctest::Finish("TestCodecGuarantees");
}
