% exit at the top level
exit
% expect error: invalidexit in 'exit'
