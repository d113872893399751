// The bottom area: the timeline (see src/timeline/).
export { TimelinePanel as Timeline } from '../timeline/TimelinePanel';
