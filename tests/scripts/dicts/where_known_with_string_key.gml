% where and known accept a string for a name key
userdict "kk" 1 put userdict "kk" known = userdict /kk known = "kk" where {pop "found" =} if
% expect: true
% expect: true
% expect: found
