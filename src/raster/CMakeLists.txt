vc_module(raster PUBLIC vc::core vc::math)
