#include "reference/packing/voronoi.hpp"
