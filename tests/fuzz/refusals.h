// refusals.h: what the kernel fuzz targets expect of the code they drive: a GeomError (a
// refusal with a message, or a work limit met) is the expected outcome for most inputs, and any
// other exception escaping is a finding, reported through the target's own finding().
#pragma once
#include <exception>
#include <string>

#include "geom.h"

template <class Body, class Finding>
void refusalsOnly(const char* what, Body&& body, Finding&& finding) {
  try {
    body();
  } catch (const gk::GeomError&) {
    // refused with a message, or stopped by the work limit
  } catch (const std::exception& e) {
    finding(("exception other than GeomError escaped " + std::string(what) + ":").c_str(), e.what());
  } catch (...) {
    finding(("non-std exception escaped " + std::string(what)).c_str(), "");
  }
}
