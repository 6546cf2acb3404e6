#include "kernels/packing/dem_omp.hpp"
