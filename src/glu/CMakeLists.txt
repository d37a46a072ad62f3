vc_module(glu PUBLIC vc::gl vc::pipeline vc::math vc::mesh)
