# test_lattices.py: each lattice of the catalogue (scripts/lattice.gml -D lattice=NAME) frames the
# built-in amphora and one of three shared scans, in turn down the catalogue so that the catalogue
# covers all three (GMLRUN_LATTICE_SCANS=all frames all three with each lattice, 2x the time; the
# scans are skipped where ../shared/artefacts is absent), checked as
# the main job is (test_octet.job: PrusaSlicer finds each half manifold and one part, clearance
# certified and measured by Open3D >= the set value, removable by the report and by the ray
# caster, the halves' intersection 0 by Manifold, each oracle proved on its control first). The
# graded octet must keep the contact radius (within 1 %) and weigh at least 25 % less than the
# same struts at that radius (the report's uniform mass), on each. octet runs the amphora only
# here: it is octet_truss.gml, which cli/test_octet runs on every scan.
# Usage: test_lattices.py GMLRUN LATTICE   (CMake registers one case per lattice: they run side
#        by side under ctest -j); test_lattices.py --list
import os
import sys

LATTICES = ["cubic", "bcc", "bccz", "fcc", "octet", "kelvin", "diamond", "rhombic", "foam", "graded_octet"]
if len(sys.argv) > 1 and sys.argv[1] == "--list":
    print("\n".join(LATTICES))
    sys.exit(0)

import test_octet  # noqa: E402  (its job and oracles; importing runs no job)
from common import check, finish  # noqa: E402

# Three scans of different kinds: an open mug in cm, a large bust at 8 cells, an open pig scan.
SCANS = {"mug.obj": ["-D", "units=cm"], "laurana50k.ply": ["-D", "cells=8"], "pig.stl": []}


def graded(name, rep, files):
    lat = rep.get("lattice", {})
    r = rep["parameters"]["radius"]
    check(lat.get("field") is True and lat.get("contact_radius_mm", 0) >= 0.99 * r,
          "%s: the graded octet keeps the contact radius (%.3f mm, radius %.3f)" % (name, lat.get("contact_radius_mm", 0), r))
    m, u = lat.get("mass_g", 0), lat.get("uniform_mass_g", 0)
    check(0 < m <= 0.75 * u, "%s: it weighs %.1f g, %.0f %% less than the uniform lattice at the contact radius (%.1f g)"
          % (name, m, 100 * (1 - m / u) if u else 0, u))
    check(abs(m - sum(p["mass_g"] for p in rep["parts"])) <= 1e-6 * m, "%s: the lattice's mass is the halves'" % name)


def main(lattice):
    if lattice not in LATTICES:
        sys.exit("test_lattices.py: no lattice %r (see --list)" % lattice)
    todo = [("amphora", None, "mm", [])]
    # octet is octet_truss.gml, which cli/test_octet frames every shared scan with
    scans = list(SCANS.items())
    if os.environ.get("GMLRUN_LATTICE_SCANS") != "all":
        turn = [l for l in LATTICES if l != "octet"].index(lattice) if lattice != "octet" else 0
        scans = [scans[turn % len(scans)]]
    for scan, extra in ([] if lattice == "octet" else scans):
        t = test_octet.shared_job(scan)
        if t:
            todo.append((t[0], t[1], t[2], extra))
    oracles = test_octet.prove_oracles()
    rows = []
    for name, path, units, extra in todo:
        r = test_octet.job("%s-%s" % (lattice, name), path, units, extra + ["-D", "lattice=" + lattice], oracles,
                           script="scripts/lattice.gml", test="test_lattices", more=graded if lattice == "graded_octet" else None)
        if r:
            rows.append(r)
    test_octet.print_rows(rows)
    for r in rows:
        lat = r["rep"].get("lattice", {})
        print("%s: mass %.2f g (uniform at the contact radius %.2f g), contact radius %.3f mm, %.1f s" % (
            r["name"], lat.get("mass_g", 0), lat.get("uniform_mass_g", 0), lat.get("contact_radius_mm", 0), r["rep"]["seconds"]))
    finish()


main(sys.argv[2])
