  header.begin
    version = 1
    type    = 1
  header.end
  spline.begin
    units.len.f = 1000
    spline.order = 5
    point.begin
-10 1
-5 0.5
0 0
5 0.5
10 1
    point.end
  spline.end
