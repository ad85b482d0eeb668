{robot: {radius_m: 1e-1}, mapper: {hit_logodds: .9}}
