% systemdict is read-only
systemdict begin /x 1 def
% expect error: invalidaccess in 'def'
