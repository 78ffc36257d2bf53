// A decoder decodes each frame into a working copy of its models, so that a refused packet leaves
// the sequence's models as they were. Copying every model back before each frame (three axes of 72
// size classes, 87 KB a vertex block) cost more than decoding the frame's few corrections at the
// coarse bounds; a frame touches only the classes of the residuals it decodes, so the copy
// remembers those, and making it equal to the sequence's models again copies only them.
#ifndef AffineOctreeStaleResidualClasses_h
#define AffineOctreeStaleResidualClasses_h

#include "ResidualCoder.h"

#include <bitset>

namespace aoc
{

/// Which classes of three ResidualModels (one per axis) a working copy may hold differently from
/// the models it was copied from.
class StaleResidualClasses
{
public:
  void Mark(int axis, int sizeClass) { this->Stale[axis].set(static_cast<std::size_t>(sizeClass)); }

  /// Makes `copy` equal to `source` in the stale classes; nothing is stale after.
  void Refresh(ResidualModels (&copy)[3], const ResidualModels (&source)[3])
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int sizeClass = 0; this->Stale[axis].any() && sizeClass < ResidualModels::Classes;
           ++sizeClass)
      {
        if (this->Stale[axis].test(static_cast<std::size_t>(sizeClass)))
        {
          copy[axis].CopyClass(source[axis], sizeClass);
          this->Stale[axis].reset(static_cast<std::size_t>(sizeClass));
        }
      }
    }
  }

  /// For a copy made whole from its source.
  void Clear()
  {
    for (std::bitset<ResidualModels::Classes>& axis : this->Stale)
    {
      axis.reset();
    }
  }

private:
  std::bitset<ResidualModels::Classes> Stale[3];
};

} // namespace aoc

#endif
