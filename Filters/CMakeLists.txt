set(classes
  vtkAffineOctreeDecoder
  vtkAffineOctreeEncoder
  vtkAffineOctreePieceReader
  vtkAffineOctreePieceWriter
  vtkAffineOctreeReader
  vtkAffineOctreeTemporalAlgorithm
  vtkAffineOctreeWriter)

vtk_module_add_module(AffineOctree::Filters
  CLASSES ${classes}
  SOURCES vtkAffineOctreeBoundary.cxx vtkAffineOctreeData.cxx vtkAffineOctreePieces.cxx
    vtkAffineOctreeWalkExecutive.cxx
  PRIVATE_HEADERS vtkAffineOctreeBoundary.h vtkAffineOctreeData.h vtkAffineOctreePieces.h
    vtkAffineOctreeWalkExecutive.h)
vtk_module_link(AffineOctree::Filters PRIVATE AffineOctreeCore)
