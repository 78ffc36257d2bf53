// The executive of the AffineOctree algorithms that walk time (the filters with CONTINUE_EXECUTING,
// the reader within one request). VTK's streaming executive repeats a continued update until the
// algorithm clears the flag, but when the input fails the algorithm never runs again to clear it,
// and the loop never ends. This executive ends the walk instead, and lets the algorithm report
// which frame failed. It also re-executes an algorithm whose last output was aborted, when the
// same time is asked for again: VTK 9.2's executive would keep the empty aborted output, since
// aborting a walk (rightly) does not mark the algorithm modified. Not wrapped.
#ifndef vtkAffineOctreeWalkExecutive_h
#define vtkAffineOctreeWalkExecutive_h

#include "vtkCompositeDataPipeline.h"

class vtkAffineOctreeWalkExecutive : public vtkCompositeDataPipeline
{
public:
  static vtkAffineOctreeWalkExecutive* New();
  vtkTypeMacro(vtkAffineOctreeWalkExecutive, vtkCompositeDataPipeline);

protected:
  vtkAffineOctreeWalkExecutive() = default;
  ~vtkAffineOctreeWalkExecutive() override = default;

  int UpdateData(int outputPort) override;
  int NeedToExecuteData(int outputPort,
    vtkInformationVector** inInfoVec,
    vtkInformationVector* outInfoVec) override;

private:
  vtkAffineOctreeWalkExecutive(const vtkAffineOctreeWalkExecutive&) = delete;
  void operator=(const vtkAffineOctreeWalkExecutive&) = delete;
};

#endif
