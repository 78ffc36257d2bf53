set(classes
  vtkAffineOctreeDecoder
  vtkAffineOctreeEncoder
  vtkAffineOctreeReader
  vtkAffineOctreeTemporalAlgorithm
  vtkAffineOctreeWriter)

vtk_module_add_module(AffineOctree::Filters
  CLASSES ${classes}
  SOURCES vtkAffineOctreeArrays.cxx vtkAffineOctreeBoundary.cxx vtkAffineOctreeData.cxx
    vtkAffineOctreeWalkExecutive.cxx
  PRIVATE_HEADERS vtkAffineOctreeArrays.h vtkAffineOctreeBoundary.h vtkAffineOctreeData.h
    vtkAffineOctreeWalkExecutive.h)
vtk_module_link(AffineOctree::Filters PRIVATE AffineOctreeCore)
