vc_module(mesh PUBLIC vc::core vc::math)
