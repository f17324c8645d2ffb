% a called procedure that opens its own frame does not see or change the caller's registers
/g {usereg 2 !x :x} def
{usereg 1 !x g :x} exec = =
% expect: 1
% expect: 2
