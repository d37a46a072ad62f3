vc_module(imgproc PUBLIC vc::core vc::math vc::raster PRIVATE hwy::hwy)
