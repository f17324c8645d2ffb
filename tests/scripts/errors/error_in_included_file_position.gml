% an error in a file run from the script is reported at its position in that file
"helpers/bad.inc" run
% expect error: typecheck in 'add'
% expect stderr: bad.inc:3:13: typecheck in 'add'
