# vtkfilters: owned by the filters work (issue 5)
