% exit with no enclosing loop
1 exit
% expect error: invalidexit in 'exit'
