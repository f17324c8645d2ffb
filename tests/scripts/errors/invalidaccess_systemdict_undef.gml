% operators cannot be removed from systemdict
systemdict /add undef
% expect error: invalidaccess in 'undef'
