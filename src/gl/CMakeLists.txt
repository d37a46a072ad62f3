vc_module(gl PUBLIC vc::pipeline)
