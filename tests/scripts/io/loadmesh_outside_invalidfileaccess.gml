% the sandbox: reading a file outside the script's folder, the artefact, -I and -o folders is refused
"/etc/hostname" loadmesh
% expect error: invalidfileaccess in 'loadmesh'
% expect stderr: add -I DIR, or run with --unsafe
