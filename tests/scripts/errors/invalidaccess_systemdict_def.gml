% def into systemdict is refused
systemdict begin /x 1 def
% expect error: invalidaccess in 'def'
% expect stderr: systemdict
