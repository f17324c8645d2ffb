% A mesh file that cannot be read is refused, naming it (exit status 2).
"no/such/scan.stl" loadmesh
% expect error: ioerror in 'loadmesh'
% expect stderr: no/such/scan.stl
