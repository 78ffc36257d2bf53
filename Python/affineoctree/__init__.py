"""AffineOctree: the Affine-Octree animated-mesh codec.

numpy: compress / decompress (bytes), save / load (.aoc files), info. Where the package was built
with ParaView, the VTK classes (vtkAffineOctreeEncoder, vtkAffineOctreeReader, ...) are here too."""
import importlib.util

from ._codec import CodecError, compress, decompress, info, load, save
from ._core import format_version

# Built by the ParaView build only; a pip install has no VTK part.
if importlib.util.find_spec(__name__ + ".AffineOctreeFilters") is not None:
    from .AffineOctreeFilters import *  # noqa: F401,F403
