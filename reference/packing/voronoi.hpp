#pragma once
// Packing statistics with CGAL (issue 4, item 3): placeholder, filled by the voronoi work.
