% stopped restores neither the dictionary stack nor definitions made before the error (as Ghostscript)
/x 1 def
countdictstack {5 dict begin /x 2 def 1 0 div} stopped pop pop pop countdictstack exch sub = x =
end x =
% expect: 1
% expect: 2
% expect: 1
