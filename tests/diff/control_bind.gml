% bind replaces operator names by operators, also in nested procedures
{ 1 2 add } bind ==
{ dup mul { exch sub } if } bind ==
{ 1 array aload pop } bind ==
/p { 3 4 add } bind def /p load ==
p ==
/add { mul } def
{ 2 3 add } exec ==
/p2 { 2 3 add } def p2 ==
p ==
/add load type == /p load 2 get type ==
/myproc { 1 } def { myproc 5 } bind ==
{ 1 2 { 3 sub } } bind 2 get ==
{ } bind ==
/r { 4 5 sub } def /r load bind pop r ==
