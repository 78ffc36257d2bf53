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
  SOURCES vtkAffineOctreeArrays.cxx vtkAffineOctreeBoundary.cxx vtkAffineOctreeData.cxx
    vtkAffineOctreeLeafSet.cxx
    vtkAffineOctreePieces.cxx vtkAffineOctreeWalkExecutive.cxx
  PRIVATE_HEADERS vtkAffineOctreeArrays.h vtkAffineOctreeBoundary.h vtkAffineOctreeData.h
    vtkAffineOctreeLeafSet.h vtkAffineOctreePieces.h
    vtkAffineOctreeWalkExecutive.h)
vtk_module_link(AffineOctree::Filters PRIVATE AffineOctreeCore)
