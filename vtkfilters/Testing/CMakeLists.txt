# Tests of the splat metrics. Labels: unit (VTK-free), vtk (filters), mpi via vtk.
