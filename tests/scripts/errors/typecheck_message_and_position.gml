% the report is file:line:col: error in 'op': what was expected and what was found
/x 1 def
x "a" add
% expect error: typecheck in 'add'
% expect stderr: typecheck_message_and_position.gml:3:7: typecheck in 'add': operand 2 must be a number or vector, got string
