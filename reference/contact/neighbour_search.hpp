#pragma once
// Fast contact search (issue 4, item 3): placeholder, filled by the neighbour-search work.
