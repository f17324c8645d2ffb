/d << 10 {0 4  counttomark 1 10 { } rand =} loop 1  {
1{use.0