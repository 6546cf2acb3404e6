#pragma once
// OpenMP DEM force loop (issue 4, item 8): placeholder, filled by the DEM kernel work.
