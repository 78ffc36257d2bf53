#include "vtkAffineOctreeWalkExecutive.h"

#include "vtkAffineOctreeTemporalAlgorithm.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkAffineOctreeWalkExecutive);

//------------------------------------------------------------------------------
int vtkAffineOctreeWalkExecutive::UpdateData(int outputPort)
{
  const int result = this->Superclass::UpdateData(outputPort);
  if (!result && this->ContinueExecuting)
  {
    this->ContinueExecuting = 0;
    if (auto* walker = vtkAffineOctreeTemporalAlgorithm::SafeDownCast(this->GetAlgorithm()))
    {
      walker->AbortWalk();
    }
  }
  return result;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeWalkExecutive::NeedToExecuteData(int outputPort,
  vtkInformationVector** inInfoVec,
  vtkInformationVector* outInfoVec)
{
  vtkInformation* outInfo =
    outputPort >= 0 ? outInfoVec->GetInformationObject(outputPort) : nullptr;
  if (outInfo && outInfo->Get(vtkAlgorithm::ABORTED()))
  {
    return 1;
  }
  return this->Superclass::NeedToExecuteData(outputPort, inInfoVec, outInfoVec);
}
