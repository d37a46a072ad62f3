vc_module(shapes PUBLIC vc::mesh vc::math)
