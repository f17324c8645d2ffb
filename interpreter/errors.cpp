// errors.cpp: names of the error codes, as PostScript spells them.
#include "errors.h"

namespace gml {

const char* errName(Err e) {
  switch (e) {
#define X(n)   \
  case Err::n: \
    return #n;
    GML_ERRORS(X)
#undef X
  }
  return "unregistered";
}

}  // namespace gml
