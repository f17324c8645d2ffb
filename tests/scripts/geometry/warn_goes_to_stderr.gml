% warn prints a warning line on standard error, not standard output.
"check the units" warn "done" =
% expect: done
% expect stderr: gmlrun: warning: check the units
