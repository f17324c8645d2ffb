% run of a file that does not exist: ioerror, exit status 2
"no/such/file.gml" run
% expect error: ioerror in 'run'
% expect stderr: no/such/file.gml
