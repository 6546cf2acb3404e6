#include "reference/contact/neighbour_search.hpp"
