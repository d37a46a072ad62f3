vc_module(io PUBLIC vc::core vc::math vc::mesh PRIVATE PkgConfig::SPNG PkgConfig::JPEG ZLIB::ZLIB hwy::hwy)
