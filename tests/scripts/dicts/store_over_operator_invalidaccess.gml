% store of a name found in systemdict would change systemdict: invalidaccess (as Ghostscript)
{/add 5 store} stopped = $error /errorname get = 1 2 add =
% expect: true
% expect: invalidaccess
% expect: 3
