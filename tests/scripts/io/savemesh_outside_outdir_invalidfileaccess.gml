% the sandbox: writing outside the -o folder (an absolute path, or ../ out of it) is refused
% args: -o /tmp/gmlrun_golden_io_sandbox -I {here}/../geometry
"../geometry/cube.inc" run
{ unitcube "/tmp/gmlrun_golden_outside.stl" savemesh } stopped = $error /errorname get =
{ << /a 1 >> outdir "/../gmlrun_golden_outside.json" concat writejson } stopped = $error /errorname get =
unitcube outdir "/sub/../../cube.stl" concat savemesh
% expect: true
% expect: invalidfileaccess
% expect: true
% expect: invalidfileaccess
% expect error: invalidfileaccess in 'savemesh'
% expect stderr: may write only inside '/tmp/gmlrun_golden_io_sandbox/'
