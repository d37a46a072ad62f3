vc_module(calib PUBLIC vc::imgproc vc::math vc::core)
