% A mesh file that cannot be read is refused, naming it (exit status 2). -I . lets the script
% read the current folder, so the sandbox does not refuse the path first.
% args: -I .
"no/such/scan.stl" loadmesh
% expect error: ioerror in 'loadmesh'
% expect stderr: no/such/scan.stl
