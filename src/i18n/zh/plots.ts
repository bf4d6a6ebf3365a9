import type { Messages } from '../messages';

export const plots: Messages['plots'] = {
  errorTitle: (r) => `每次迭代的误差 ${r}（对数坐标）`,
  lmTitle: (lambda, rho) => `LM：每次试探的 ${lambda}（对数）和 ${rho}`,
  muTitle: (mu, step) => `每次试探的 ${mu} 和 ${step}（对数）`,
  iteration: '迭代',
  onlyLm: '只有列文伯格-马夸尔特法才有带阻尼 λ 和增益比 ρ 的试探。',
};
