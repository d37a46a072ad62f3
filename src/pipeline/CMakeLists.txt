vc_module(pipeline PUBLIC vc::core vc::math vc::raster PRIVATE hwy::hwy)
